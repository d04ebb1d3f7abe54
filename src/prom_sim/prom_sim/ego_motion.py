"""The `ego` preset: moving-camera training data. The camera rides on an ego robot that drives among 0–2 crossers.

Each video is one SimEnv episode filmed by the ego's own camera, one frame per control step. The ego drives one of
four ways, drawn per video: `wander` (smooth random speed and turn rate), `stop_go` (wander, with stops of 1–3 s),
`turns` (straight stretches, turns on the spot and tight arcs) and `avoid` (heads for a goal and steers round the
nearest crosser ahead, as a planner would). The crossers are SimEnv's own PID robots, timed to cross the ego's way.
Per frame, the manifest (format 2) records the ego's true pose, its wheel odometry (pose and twist), the command it
was given for the next step, and every crosser's pose, all in the world frame (the ego starts at the origin).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .environments import ARM_ENVIRONMENTS, PAPER_ENVIRONMENT
from .robot import MAX_SPEED, MAX_TURN_RATE

DRIVERS = ('wander', 'stop_go', 'turns', 'avoid')
EGO_ENVIRONMENTS = (PAPER_ENVIRONMENT, *ARM_ENVIRONMENTS)
EGO_VIDEOS_PER_CELL = 3          # 5 environments × 4 drivers × 3 = 60 videos of 20 s at 10 fps: about 11 k
EGO_DURATION = 20.0              # windows of 20 frames, what trains in about an hour on 2 cores
EGO_FPS = 10.0                   # the model's frame period; a frame per SimEnv control step
# What each per-frame row of a manifest's `ego.frames` holds (world frame, SI units): the command is the one sent
# right after the frame, driven until the next.
EGO_COLUMNS = ('t', 'x', 'y', 'yaw', 'odom_x', 'odom_y', 'odom_yaw', 'odom_v', 'odom_w', 'cmd_v', 'cmd_w')


@dataclass(frozen=True)
class EgoVideoSpec:
    path: str                     # <environment>/<driver>/<name>.avi
    environment: str
    trajectory_type: str          # the driver
    crossers: int
    seed: int
    fps: float = EGO_FPS
    width: int = 320
    height: int = 240
    max_duration: float = EGO_DURATION


def ego_preset(seed: int, fps: float, width: int, height: int) -> list[EgoVideoSpec]:
    """Every environment × driver, `EGO_VIDEOS_PER_CELL` times; crossers 0, 1, 2 in turn. Cell-major repeats, so the
    first 20 videos cover every cell (--limit)."""
    specs = []
    index = 0
    for k in range(EGO_VIDEOS_PER_CELL):
        for environment in EGO_ENVIRONMENTS:
            for driver in DRIVERS:
                ss = np.random.SeedSequence((seed, 2, index))
                crossers = (k + index) % 3
                specs.append(EgoVideoSpec(
                    path=f'{environment}/{driver}/{driver}_{k}.avi', environment=environment, trajectory_type=driver,
                    crossers=crossers, seed=int(ss.generate_state(1)[0]), fps=fps, width=width, height=height))
                index += 1
    return specs


class Driver:
    """The ego's commands, one per control step, from its kind and a seeded generator."""

    def __init__(self, kind: str, rng: np.random.Generator, dt: float) -> None:
        if kind not in DRIVERS:
            raise ValueError(f'unknown driver {kind!r}: choose from {", ".join(DRIVERS)}')
        self.kind, self.rng, self.dt = kind, rng, dt
        self.v, self.w = 0.15, 0.0
        self.until, self.segment = 0.0, ('stop', 0.0, 0.0)     # turns / stop_go: the current segment (from t = 0)
        self.goal = np.array([rng.uniform(2.5, 4.0), rng.uniform(-1.0, 1.0)])

    def command(self, t: float, info: dict[str, Any]) -> tuple[float, float]:
        if self.kind == 'avoid':
            return self._avoid(info)
        if self.kind == 'turns':
            return self._turns(t)
        v, w = self._wander()
        if self.kind == 'stop_go':
            if t >= self.until:
                stop = self.segment[0] == 'drive'
                self.segment = ('stop' if stop else 'drive', 0.0, 0.0)
                self.until = t + (self.rng.uniform(1.0, 3.0) if stop else self.rng.exponential(4.0) + 1.0)
            if self.segment[0] == 'stop':
                self.v, self.w = 0.0, 0.0
                return 0.0, 0.0
        return v, w

    def _wander(self) -> tuple[float, float]:
        """Ornstein–Uhlenbeck speed (mean 0.15 m/s) and turn rate (mean 0), relaxing over about 2 s."""
        theta, dt = 0.5, self.dt
        self.v += theta * (0.15 - self.v) * dt + 0.12 * math.sqrt(dt) * float(self.rng.normal())
        self.w += theta * (0.0 - self.w) * dt + 0.6 * math.sqrt(dt) * float(self.rng.normal())
        self.v = float(np.clip(self.v, -0.05, MAX_SPEED))
        self.w = float(np.clip(self.w, -0.7 * MAX_TURN_RATE, 0.7 * MAX_TURN_RATE))
        return self.v, self.w

    def _turns(self, t: float) -> tuple[float, float]:
        if t >= self.until:
            kind = str(self.rng.choice(['drive', 'spin', 'arc']))
            side = 1.0 if self.rng.random() < 0.5 else -1.0
            if kind == 'drive':
                self.segment, length = ('drive', float(self.rng.uniform(0.1, MAX_SPEED)), 0.0), self.rng.uniform(2, 4)
            elif kind == 'spin':
                self.segment, length = ('spin', 0.0, side * float(self.rng.uniform(0.5, 1.2))), self.rng.uniform(1, 2.5)
            else:
                self.segment, length = ('arc', 0.15, side * float(self.rng.uniform(0.4, 0.8))), self.rng.uniform(1, 3)
            self.until = t + float(length)
        return self.segment[1], self.segment[2]

    def _avoid(self, info: dict[str, Any]) -> tuple[float, float]:
        """Head for the goal; slow down and steer away from the nearest crosser within 1.2 m and ±60° ahead."""
        x, y, yaw = (float(v) for v in info['ego_pose'])
        to_goal = self.goal - (x, y)
        if np.hypot(*to_goal) < 0.3:   # there: a new goal ahead of where it is heading
            self.goal = np.array([x, y]) + self.rng.uniform(1.5, 3.0) * np.array([math.cos(yaw), math.sin(yaw)]) \
                + self.rng.uniform(-1.0, 1.0, 2)
            to_goal = self.goal - (x, y)
        bearing = math.atan2(to_goal[1], to_goal[0]) - yaw
        bearing = math.atan2(math.sin(bearing), math.cos(bearing))
        v, w = min(MAX_SPEED, 0.3 * float(np.hypot(*to_goal))) * max(0.0, math.cos(bearing)), 1.5 * bearing
        for cx, cy, _ in np.asarray(info['crosser_poses']).reshape(-1, 3):
            dx, dy = cx - x, cy - y
            ahead_x, ahead_y = math.cos(yaw) * dx + math.sin(yaw) * dy, math.cos(yaw) * dy - math.sin(yaw) * dx
            distance, angle = math.hypot(ahead_x, ahead_y), math.atan2(ahead_y, ahead_x)
            if distance < 1.2 and abs(angle) < math.radians(60):
                closeness = 1.0 - distance / 1.2
                v *= 1.0 - closeness
                w -= 2.0 * closeness * (1.0 if angle >= 0 else -1.0)
        return float(np.clip(v, 0.0, MAX_SPEED)), float(np.clip(w, -MAX_TURN_RATE, MAX_TURN_RATE))


def simulate_ego(spec: EgoVideoSpec, render: bool = True) -> tuple[list[np.ndarray], dict[str, Any]]:
    """Run one video: its frames (H, W, 3) RGB and its manifest fields (`ego`, `crossers`)."""
    from .env import SimEnv, SimEnvConfig

    dt = 1.0 / spec.fps
    n_max = int(math.floor(spec.max_duration * spec.fps)) + 1
    env = SimEnv(SimEnvConfig(environment=spec.environment, width=spec.width, height=spec.height, control_period=dt,
                              max_steps=n_max, crossers=spec.crossers, goal_tolerance=0.0))
    rng = np.random.default_rng(spec.seed)
    driver = Driver(spec.trajectory_type, rng, dt)
    frames: list[np.ndarray] = []
    rows: list[list[float]] = []
    crossers: list[list[list[float]]] = [[] for _ in range(spec.crossers)]
    collided = False
    try:
        obs, info = env.reset(seed=int(rng.integers(2 ** 31)))
        for _ in range(n_max):
            if render:
                frames.append(obs)
            v, w = driver.command(float(info['time']), info)
            t = round(float(info['time']), 6)
            rows.append([t, *(float(a) for a in info['ego_pose']), *(float(a) for a in info['odometry']), v, w])
            for i, pose in enumerate(np.asarray(info['crosser_poses']).reshape(-1, 3)):
                crossers[i].append([t, *(float(a) for a in pose)])
            if len(rows) == n_max:
                break
            obs, _, terminated, truncated, info = env.step(np.array([v, w]))
            if terminated or truncated:
                collided = bool(info['collision'])
                break
    finally:
        env.close()
    return frames, {
        'ego': {'driver': spec.trajectory_type, 'collided': collided, 'columns': list(EGO_COLUMNS),
                'frames': [[round(v, 6) for v in row] for row in rows]},
        'crossers': [{'name': f'crosser{i}', 'poses': [[round(v, 6) for v in p] for p in poses]}
                     for i, poses in enumerate(crossers)],
    }
