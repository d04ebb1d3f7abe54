"""Wheel odometry with noise and drift, as a robot's base controller reports it: the measured velocity, integrated.

Each episode draws a scale error of the linear speed and a bias of the turn rate (systematic: they make the pose
drift), and each step adds white noise to both; the pose is the exact-arc integral of the measured velocity. All
randomness comes from the generator it is reset with. `OdometryNoise()` with zeros everywhere is ground truth.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class OdometryNoise:
    linear_std: float = 0.01        # m/s, white noise on each step's measured forward speed
    angular_std: float = 0.02       # rad/s, white noise on each step's measured turn rate
    linear_scale_std: float = 0.01  # spread of the per-episode scale error of the forward speed (0.01 = 1 %)
    angular_bias_std: float = 0.002  # rad/s, spread of the per-episode turn-rate bias

    def __post_init__(self) -> None:
        if min(self.linear_std, self.angular_std, self.linear_scale_std, self.angular_bias_std) < 0:
            raise ValueError('odometry noise levels must be >= 0')


class WheelOdometry:
    """reset(rng, pose) at the start of an episode, then step(v, w, dt) with the true velocity each step."""

    def __init__(self, noise: OdometryNoise) -> None:
        self.noise = noise
        self._rng = np.random.default_rng(0)
        self.scale, self.bias = 1.0, 0.0
        self.pose = np.zeros(3)
        self.velocity = np.zeros(2)     # the measured (v, w) of the last step

    def reset(self, rng: np.random.Generator, pose: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> None:
        self._rng = rng
        self.scale = 1.0 + float(rng.normal(0.0, self.noise.linear_scale_std))
        self.bias = float(rng.normal(0.0, self.noise.angular_bias_std))
        self.pose = np.array(pose, dtype=np.float64)
        self.velocity = np.zeros(2)

    def step(self, v: float, w: float, dt: float) -> None:
        n = self.noise
        v_measured = v * self.scale + float(self._rng.normal(0.0, n.linear_std))
        w_measured = w + self.bias + float(self._rng.normal(0.0, n.angular_std))
        x, y, yaw = (float(v) for v in self.pose)
        if abs(w_measured) < 1e-9:
            x, y = x + v_measured * dt * math.cos(yaw), y + v_measured * dt * math.sin(yaw)
        else:
            r = v_measured / w_measured
            x += r * (math.sin(yaw + w_measured * dt) - math.sin(yaw))
            y -= r * (math.cos(yaw + w_measured * dt) - math.cos(yaw))
        yaw = math.atan2(math.sin(yaw + w_measured * dt), math.cos(yaw + w_measured * dt))
        self.pose = np.array([x, y, yaw])
        self.velocity = np.array([v_measured, w_measured])
