"""A TurtleBot-sized differential-drive robot (MJCF), its wheel kinematics, and the PID controller that drives it.

The robot is a free body on two velocity-servoed wheels and two frictionless casters, so it moves only through wheel
contact with the floor (slip, inertia and collisions come from MuJoCo, not from a kinematic shortcut).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

# TurtleBot 2 (Kobuki base) proportions, metres.
BASE_RADIUS = 0.17
BODY_HEIGHT = 0.32  # top plate
WHEEL_RADIUS = 0.035
WHEEL_SEPARATION = 0.23
MAX_SPEED = 0.30  # m/s
MAX_TURN_RATE = 2.0  # rad/s
MAX_WHEEL_SPEED = (MAX_SPEED + MAX_TURN_RATE * WHEEL_SEPARATION / 2) / WHEEL_RADIUS  # rad/s


def _f(values: tuple[float, ...] | list[float]) -> str:
    return ' '.join(f'{v:.6g}' for v in values)


def robot_xml(name: str, pose: tuple[float, float, float], rgba: tuple[float, ...], accent: tuple[float, ...],
              group: int = 0, camera_xml: str = '') -> str:
    """MJCF <body> of one robot at pose (x, y, yaw); `group` lets a robot's own camera hide it."""
    x, y, yaw = pose
    dark = (0.05, 0.05, 0.05, 1.0)
    posts = ''.join(
        f'<geom name="{name}_post{i}" type="cylinder" size="0.008 0.1" pos="{_f((px, py, 0.22))}" '
        f'rgba="{_f(dark)}" contype="0" conaffinity="0" group="{group}" mass="0.01"/>'
        for i, (px, py) in enumerate(((0.1, 0.1), (0.1, -0.1), (-0.1, 0.1), (-0.1, -0.1))))
    wheels = ''.join(
        f'<body name="{name}_wheel_{side}" pos="0 {sy * WHEEL_SEPARATION / 2:.6g} {WHEEL_RADIUS}">'
        f'<joint name="{name}_wheel_{side}" type="hinge" axis="0 1 0" armature="0.002" damping="0.0005"/>'
        f'<geom name="{name}_wheel_{side}" type="cylinder" size="{WHEEL_RADIUS} 0.011" zaxis="0 1 0" '
        f'rgba="{_f(dark)}" friction="1.5 0.02 0.001" mass="0.1" group="{group}" condim="3"/></body>'
        for side, sy in (('l', 1.0), ('r', -1.0)))
    casters = ''.join(
        f'<geom name="{name}_caster{i}" type="sphere" size="0.015" pos="{cx:.6g} 0 0.019" condim="1" '
        f'rgba="{_f(dark)}" mass="0.01" group="{group}"/>'
        for i, cx in enumerate((0.13, -0.13)))
    return (
        f'<body name="{name}" pos="{x:.9g} {y:.9g} 0" euler="0 0 {yaw:.9g}">'
        f'<freejoint name="{name}_root"/>'
        f'<geom name="{name}_base" type="cylinder" size="{BASE_RADIUS} 0.05" pos="0 0 0.07" rgba="{_f(rgba)}" '
        f'mass="2.2" group="{group}" condim="3" friction="0.3 0.005 0.0001"/>'
        f'<geom name="{name}_plate1" type="cylinder" size="0.16 0.006" pos="0 0 0.2" rgba="{_f(accent)}" '
        f'contype="0" conaffinity="0" group="{group}" mass="0.1"/>'
        f'<geom name="{name}_plate2" type="cylinder" size="0.16 0.006" pos="0 0 {BODY_HEIGHT - 0.006:.6g}" '
        f'rgba="{_f(rgba)}" contype="0" conaffinity="0" group="{group}" mass="0.1"/>'
        f'<geom name="{name}_column" type="cylinder" size="0.11 0.09" pos="0 0 0.21" rgba="{_f(rgba)}" '
        f'contype="0" conaffinity="0" group="{group}" mass="0.1"/>'
        f'{posts}{casters}{wheels}{camera_xml}</body>')


def actuators_xml(name: str) -> str:
    return ''.join(
        f'<velocity name="{name}_wheel_{side}" joint="{name}_wheel_{side}" kv="0.4" '
        f'ctrlrange="{-MAX_WHEEL_SPEED:.6g} {MAX_WHEEL_SPEED:.6g}" forcerange="-2 2"/>'
        for side in ('l', 'r'))


def wheel_speeds(v: float, omega: float) -> tuple[float, float]:
    """(left, right) wheel angular speeds, rad/s, for a unicycle command (v m/s forward, omega rad/s CCW)."""
    left = (v - omega * WHEEL_SEPARATION / 2) / WHEEL_RADIUS
    right = (v + omega * WHEEL_SEPARATION / 2) / WHEEL_RADIUS
    return left, right


def wrap_angle(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


@dataclass(frozen=True)
class PIDGains:
    """Gains of the go-to-point controller; one set per run, drawn at random, so no two trajectories are equal."""
    kp_distance: float = 0.6
    ki_distance: float = 0.0
    kd_distance: float = 0.05
    kp_heading: float = 2.0
    ki_heading: float = 0.02
    kd_heading: float = 0.1
    v_max: float = 0.22
    omega_max: float = 1.5

    @classmethod
    def sample(cls, rng: np.random.Generator) -> PIDGains:
        return cls(kp_distance=float(rng.uniform(0.4, 1.0)), ki_distance=float(rng.uniform(0.0, 0.05)),
                   kd_distance=float(rng.uniform(0.0, 0.1)), kp_heading=float(rng.uniform(1.2, 3.0)),
                   ki_heading=float(rng.uniform(0.0, 0.1)), kd_heading=float(rng.uniform(0.0, 0.2)),
                   v_max=float(rng.uniform(0.18, 0.26)), omega_max=float(rng.uniform(1.0, 1.8)))

    def to_dict(self) -> dict[str, float]:
        return {k: round(v, 6) for k, v in asdict(self).items()}


class PIDController:
    """Drives a unicycle to a sequence of waypoints: PID on the distance error (speed) and on the heading error (turn
    rate); forward speed is scaled by cos(heading error) so the robot turns before it drives off."""

    def __init__(self, gains: PIDGains, waypoints: list[tuple[float, float]], tolerance: float = 0.05,
                 pass_radius: float = 0.15) -> None:
        self.gains = gains
        self.waypoints = list(waypoints)
        self.tolerance = tolerance  # at the final goal
        self.pass_radius = pass_radius  # at intermediate waypoints
        self.index = 0
        self._int_d = 0.0
        self._int_h = 0.0
        self._prev: tuple[float, float] | None = None

    @property
    def goal(self) -> tuple[float, float]:
        return self.waypoints[-1]

    @property
    def done(self) -> bool:
        return self.index >= len(self.waypoints)

    def command(self, pose: tuple[float, float, float], dt: float) -> tuple[float, float]:
        """(v, omega) for the robot at pose (x, y, yaw)."""
        x, y, yaw = pose
        while not self.done:
            tx, ty = self.waypoints[self.index]
            last = self.index == len(self.waypoints) - 1
            if math.hypot(tx - x, ty - y) > (self.tolerance if last else self.pass_radius):
                break
            self.index += 1
            self._prev = None
        if self.done:
            return 0.0, 0.0
        tx, ty = self.waypoints[self.index]
        last = self.index == len(self.waypoints) - 1
        g = self.gains
        e_d = math.hypot(tx - x, ty - y)
        if not last:  # keep cruising through intermediate waypoints
            e_d = max(e_d, g.v_max / max(g.kp_distance, 1e-6))
        e_h = wrap_angle(math.atan2(ty - y, tx - x) - yaw)
        self._int_d = min(self._int_d + e_d * dt, 1.0)
        self._int_h = max(-1.0, min(self._int_h + e_h * dt, 1.0))
        d_d, d_h = 0.0, 0.0
        if self._prev is not None:
            d_d, d_h = (e_d - self._prev[0]) / dt, wrap_angle(e_h - self._prev[1]) / dt
        self._prev = (e_d, e_h)
        v = g.kp_distance * e_d + g.ki_distance * self._int_d + g.kd_distance * d_d
        v = min(max(v, 0.0), g.v_max) * max(math.cos(e_h), 0.0)
        omega = g.kp_heading * e_h + g.ki_heading * self._int_h + g.kd_heading * d_h
        omega = min(max(omega, -g.omega_max), g.omega_max)
        return v, omega
