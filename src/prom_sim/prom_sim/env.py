"""A closed-loop environment with a Gymnasium-style API, on the same scene code as the dataset generator.

An ego robot with the dataset's camera must reach a goal while robots cross its path under PID. Action: a unicycle
command (v m/s, omega rad/s) held for one `control_period`; observation: the ego camera's RGB frame; info: poses,
wheel odometry (noisy), clearance. Collision is a MuJoCo contact. `future_poses` gives the crossers' true future (an
oracle's). All randomness comes from one generator seeded in `reset(seed=...)`.

    env = SimEnv(SimEnvConfig()); obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(np.array([0.2, 0.0]))
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from prom_common.camera import CameraModel

from .camera import sim_camera
from .environments import environment
from .errors import PresetError
from .odometry import OdometryNoise, WheelOdometry
from .robot import MAX_SPEED, MAX_TURN_RATE, PIDController, PIDGains
from .scene import PHYSICS_TIMESTEP, RobotSpec, Scene, SceneSpec

EGO = 'ego'
CONTROL_SUBSTEP = 0.02  # s: the crossing robots' PID rate and the collision check rate


@dataclass(frozen=True)
class Box:
    """A box-shaped space, as gymnasium.spaces.Box describes one (without depending on gymnasium)."""
    low: np.ndarray
    high: np.ndarray
    dtype: Any

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(self.low.shape)

    def contains(self, x: np.ndarray) -> bool:
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self, rng: np.random.Generator) -> np.ndarray:
        if np.issubdtype(self.dtype, np.integer):
            return rng.integers(self.low, self.high, endpoint=True).astype(self.dtype)
        return rng.uniform(self.low, self.high).astype(self.dtype)


@dataclass(frozen=True)
class SimEnvConfig:
    environment: str = 'sim_lab'
    width: int = 320
    height: int = 240
    control_period: float = 0.1  # s each step() lasts
    max_steps: int = 400
    crossers: int = 1
    goal_distance: float = 3.5  # m ahead of the ego's start
    goal_tolerance: float = 0.25  # m
    v_max: float = MAX_SPEED
    omega_max: float = MAX_TURN_RATE
    collision_reward: float = -10.0
    goal_reward: float = 10.0
    step_reward: float = -0.01
    camera: CameraModel | None = field(default=None)  # None: the dataset's camera at width × height
    odometry: OdometryNoise = field(default_factory=OdometryNoise)  # info['odometry']; OdometryNoise(0, 0, 0, 0): truth


class SimEnv:
    """reset(*, seed=None, options=None) -> (obs, info); step(action) -> (obs, reward, terminated, truncated, info)."""

    def __init__(self, config: SimEnvConfig | None = None) -> None:
        self.config = cfg = config or SimEnvConfig()
        if cfg.crossers < 0 or cfg.control_period < PHYSICS_TIMESTEP or cfg.max_steps < 1:
            raise PresetError('crossers >= 0, control_period >= 0.002 s and max_steps >= 1 are required')
        self.style = environment(cfg.environment)
        self.camera = cfg.camera or sim_camera(cfg.width, cfg.height)
        self.crosser_names = [f'crosser{i}' for i in range(cfg.crossers)]
        robots = (RobotSpec(EGO, (0.0, 0.0, 0.0), rgba=(0.3, 0.3, 0.35, 1.0)),
                  *(RobotSpec(n, (0.0, 3.0 * (i + 1), 0.0)) for i, n in enumerate(self.crosser_names)))
        self.scene = Scene(SceneSpec(style=self.style, robots=robots, camera=self.camera, camera_on=EGO))
        self.observation_space = Box(np.zeros((self.camera.height, self.camera.width, 3), np.uint8),
                                     np.full((self.camera.height, self.camera.width, 3), 255, np.uint8), np.uint8)
        self.action_space = Box(np.array([-cfg.v_max, -cfg.omega_max], np.float32),
                                np.array([cfg.v_max, cfg.omega_max], np.float32), np.float32)
        self._rng = np.random.default_rng()
        self._controllers: dict[str, PIDController] = {}
        self._delays: dict[str, float] = {}
        self._pauses: dict[str, list[tuple[float, float]]] = {}
        self.goal = (cfg.goal_distance, 0.0)
        self._steps = 0
        self._command = (0.0, 0.0)
        self.odometry = WheelOdometry(cfg.odometry)
        self._reset_done = False

    # ---- Gymnasium API ----------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None,
              ) -> tuple[np.ndarray, dict[str, Any]]:
        """options fix a scenario: 'goal' (x, y); 'crossers' {name: {'start': (x, y, yaw), 'goal': (x, y), and
        optionally 'delay' s before it sets off, 'waypoints' [(x, y), ...] to pass on the way, 'pauses'
        [(from_s, to_s), ...] when it stands still, 'gains' (PIDGains fields)}}."""
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        options = options or {}
        rng = self._rng
        cfg = self.config
        goal_y = float(rng.uniform(-0.3, 0.3))
        gx, gy = options.get('goal', (cfg.goal_distance, goal_y))
        self.goal = (float(gx), float(gy))
        poses: dict[str, tuple[float, float, float]] = {EGO: (0.0, 0.0, 0.0)}
        self._controllers = {}
        self._delays = {}
        self._pauses = {}
        fixed = options.get('crossers', {})
        for name in self.crosser_names:
            # Cross the ego's straight path to its goal somewhere in front of it, from one side to the other.
            side = 1.0 if rng.random() < 0.5 else -1.0
            x_cross = float(rng.uniform(1.0, 0.8 * self.goal[0]))
            sx, sy = x_cross + rng.uniform(-0.4, 0.4), side * rng.uniform(0.9, 1.5)
            end = (float(x_cross + rng.uniform(-0.4, 0.4)), float(-side * rng.uniform(0.9, 1.5)))
            start = (float(sx), float(sy), math.atan2(end[1] - sy, end[0] - sx))
            gains = PIDGains.sample(rng)
            # Wait so that it reaches the ego's path about when the ego, driving at 0.25 m/s, would get there.
            delay = max(0.0, x_cross / 0.25 - abs(start[1]) / gains.v_max + float(rng.uniform(-1.5, 1.5)))
            if name in fixed:
                sx, sy, syaw = (float(v) for v in fixed[name]['start'])
                start = (sx, sy, syaw)
                ex, ey = (float(v) for v in fixed[name]['goal'])
                end = (ex, ey)
                delay = float(fixed[name].get('delay', 0.0))
                if 'gains' in fixed[name]:
                    gains = PIDGains(**fixed[name]['gains'])
            waypoints = [(float(px), float(py)) for px, py in fixed.get(name, {}).get('waypoints', [])]
            self._pauses[name] = [(float(a), float(b)) for a, b in fixed.get(name, {}).get('pauses', [])]
            self._delays[name] = delay
            poses[name] = start
            self._controllers[name] = PIDController(gains, [*waypoints, end])
        self.scene.reset(poses, seed=int(rng.integers(2 ** 31)))
        self.odometry.reset(np.random.default_rng(int(rng.integers(2 ** 31))))
        self._steps = 0
        self._command = (0.0, 0.0)
        self._reset_done = True
        return self.scene.render(), self._info(collided=False)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if not self._reset_done:
            raise RuntimeError('call reset() before step()')
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(2), self.action_space.low, self.action_space.high)
        self._command = (float(a[0]), float(a[1]))
        before = self._distance_to_goal()
        collided = self._advance(self.scene, self._controllers, self.config.control_period, check_contact=True)
        self._steps += 1
        dist = self._distance_to_goal()
        reached = dist <= self.config.goal_tolerance
        reward = self.config.step_reward + (before - dist)
        if collided:
            reward += self.config.collision_reward
        elif reached:
            reward += self.config.goal_reward
        terminated = collided or reached
        truncated = not terminated and self._steps >= self.config.max_steps
        info = self._info(collided=collided)
        info['reached_goal'] = reached
        return self.scene.render(), float(reward), terminated, truncated, info

    def close(self) -> None:
        self.scene.close()

    # ---- ground truth for an oracle ---------------------------------------------------------------------------
    def future_poses(self, steps: int, period: float | None = None) -> np.ndarray:
        """(crossers, steps, 3) ground-truth (x, y, yaw) of each crossing robot at t + k·period, k = 1..steps
        (period defaults to control_period), simulated on a copy of the world with the ego holding its last
        command. Does not change the environment."""
        period = period or self.config.control_period
        scratch = self.scene.copy_physics()
        controllers = copy.deepcopy(self._controllers)
        out = np.zeros((len(self.crosser_names), steps, 3))
        for k in range(steps):
            self._advance(scratch, controllers, period, check_contact=False)
            for i, name in enumerate(self.crosser_names):
                out[i, k] = scratch.pose(name)
        return out

    # ---- internals --------------------------------------------------------------------------------------------
    def _advance(self, scene: Scene, controllers: dict[str, PIDController], duration: float,
                 check_contact: bool) -> bool:
        collided = False
        remaining = int(round(duration / PHYSICS_TIMESTEP))
        sub = int(round(CONTROL_SUBSTEP / PHYSICS_TIMESTEP))
        while remaining > 0:
            for name, pid in controllers.items():
                waiting = scene.time < self._delays[name] - 1e-9 or any(
                    a <= scene.time < b for a, b in self._pauses.get(name, ()))
                scene.drive(name, *((0.0, 0.0) if waiting else pid.command(scene.pose(name), CONTROL_SUBSTEP)))
            scene.drive(EGO, *self._command)
            n = min(sub, remaining)
            scene.step(n * PHYSICS_TIMESTEP)
            remaining -= n
            if scene is self.scene:
                self.odometry.step(*scene.velocity(EGO), n * PHYSICS_TIMESTEP)
            if check_contact and any(scene.touching(EGO, name) for name in controllers):
                collided = True
        if self.style.clutter:
            scene.drift_clutter(duration)
        return collided

    def _distance_to_goal(self) -> float:
        x, y, _ = self.scene.pose(EGO)
        return math.hypot(self.goal[0] - x, self.goal[1] - y)

    def _info(self, collided: bool) -> dict[str, Any]:
        return {
            'time': self.scene.time,
            'ego_pose': np.array(self.scene.pose(EGO)),
            'ego_velocity': np.array(self.scene.velocity(EGO)),
            # what the robot's wheel odometry says (noisy, drifting): (x, y, yaw, v, omega) in its start frame
            'odometry': np.concatenate([self.odometry.pose, self.odometry.velocity]),
            'crosser_poses': np.array([self.scene.pose(n) for n in self.crosser_names]).reshape(-1, 3),
            'goal': np.array(self.goal),
            'distance_to_goal': self._distance_to_goal(),
            'collision': collided,
            'min_clearance': min((self.scene.distance_between(EGO, n) for n in self.crosser_names), default=math.inf),
        }
