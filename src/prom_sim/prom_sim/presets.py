"""What each dataset preset contains: one `VideoSpec` per video, all drawn from the preset's seed.

- `paper`: the paper's virtual setup. The observer stands at the origin looking along +x; the mover drives from a
  start A to one of four goals B under PID with gains drawn per run; 20 videos per goal. A is drawn in view, on the
  other side of the image from B, 1.0–1.6 m away, with the initial heading off the bearing to B by up to ±57°, so the
  mover crosses a good part of the image and visibly corrects its heading.
- `arm`: the ARM dataset's trajectory families (straight line, arc, incline left→right, incline right→left) at three
  depths from the camera, in four environments, 4 videos per cell.
- `ego`: a moving camera: the observer is itself a robot driving among 0–2 crossers (prom_sim/ego_motion.py).

Presets join with `+` (`arm+paper`: the videos of both, each drawn as in its own preset, so a video and its split
side are the same in the union as alone).
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from .camera import DEFAULT_HFOV_DEG
from .ego_motion import EGO_FPS, EgoVideoSpec, ego_preset
from .environments import ARM_ENVIRONMENTS, PAPER_ENVIRONMENT
from .errors import PresetError
from .robot import PIDGains

# Goal points in the observer's frame, metres (paper, "Virtual Experimental Setup").
PAPER_GOALS: tuple[tuple[float, float], ...] = ((1.0, 0.8), (1.5, -0.8), (2.0, -0.8), (0.5, -0.5))
PAPER_VIDEOS_PER_GOAL = 20

ARM_TRAJECTORY_TYPES = ('straight', 'arc', 'incline_lr', 'incline_rl')
ARM_DEPTHS: dict[str, float] = {'near': 0.8, 'mid': 1.4, 'far': 2.0}  # metres from the camera
ARM_VIDEOS_PER_CELL = 4


@dataclass(frozen=True)
class VideoSpec:
    path: str  # <environment>/<trajectory_type>/<name>.avi, relative to the output folder
    environment: str
    trajectory_type: str
    start: tuple[float, float, float]  # x, y, yaw
    waypoints: tuple[tuple[float, float], ...]  # the last one is the goal
    gains: PIDGains
    seed: int
    fps: float = 30.0
    width: int = 320
    height: int = 240
    max_duration: float = 12.0  # s; the video ends earlier, `hold` seconds after the goal is reached
    hold: float = 0.5
    depth: float | None = None  # arm preset: nominal distance of the path from the camera

    @property
    def goal(self) -> tuple[float, float]:
        return self.waypoints[-1]


def _video_rng(seed: int, preset: int, index: int) -> tuple[np.random.Generator, int]:
    ss = np.random.SeedSequence((seed, preset, index))
    video_seed = int(ss.generate_state(1)[0])
    return np.random.default_rng(ss), video_seed


def _paper_start(rng: np.random.Generator, goal: tuple[float, float]) -> tuple[float, float, float]:
    gx, gy = goal
    half = math.tan(math.radians(DEFAULT_HFOV_DEG) / 2)   # the simulated camera's half field of view
    for _ in range(10_000):
        dist = rng.uniform(1.0, 1.6)
        phi = rng.uniform(-math.pi, math.pi)
        sx, sy = gx + dist * math.cos(phi), gy + dist * math.sin(phi)
        if not 0.7 <= sx <= 3.0 or abs(sy) > 0.8 * half * sx:
            continue  # out of view or too close to the camera
        if sy * gy > 0 and abs(sy) > 0.15:
            continue  # on the goal's side of the image: too little lateral motion
        heading = math.atan2(gy - sy, gx - sx) + rng.uniform(-1.0, 1.0)
        return sx, sy, math.atan2(math.sin(heading), math.cos(heading))
    raise AssertionError('no start point found')  # pragma: no cover - the region is never empty


def paper_preset(seed: int, fps: float, width: int, height: int) -> list[VideoSpec]:
    specs = []
    # k-major order, so the first N videos cover every goal (--limit).
    for k in range(PAPER_VIDEOS_PER_GOAL):
        for g, goal in enumerate(PAPER_GOALS):
            rng, video_seed = _video_rng(seed, 0, g * PAPER_VIDEOS_PER_GOAL + k)
            start = _paper_start(rng, goal)
            gains = PIDGains.sample(rng)
            specs.append(VideoSpec(
                path=f'{PAPER_ENVIRONMENT}/goal{g}/goal{g}_{k:02d}.avi', environment=PAPER_ENVIRONMENT,
                trajectory_type=f'goal{g}', start=start, waypoints=(goal,), gains=gains, seed=video_seed,
                fps=fps, width=width, height=height))
    return specs


def _arm_path(kind: str, depth: float, leftward: bool, half_fov: float, rng: np.random.Generator,
              ) -> list[tuple[float, float]]:
    """Waypoints of one ARM-style path, from its start to its end, in the observer's frame."""
    lateral = min(0.85 * half_fov * depth, 1.0)  # start/end near the image edges
    jitter = rng.uniform(-0.05, 0.05, 4)
    if kind == 'straight':
        a, b = (depth + jitter[0], lateral + jitter[1]), (depth + jitter[2], -lateral + jitter[3])
        pts = [a, b]
    elif kind == 'arc':
        bulge = (0.35 if rng.random() < 0.5 else -0.35) * depth  # towards or away from the camera
        s = np.linspace(0.0, 1.0, 9)
        pts = [(float(depth + bulge * math.sin(math.pi * t) + jitter[0]), float(lateral * (1 - 2 * t) + jitter[1]))
               for t in s]
    else:
        # Incline: starts nearer the camera and ends farther away, crossing the image.
        rise = 0.3 * depth
        near_lateral = min(0.85 * half_fov * (depth - rise), 1.0)
        sign = 1.0 if kind == 'incline_lr' else -1.0  # image left = +y
        pts = [(depth - rise + jitter[0], sign * near_lateral + jitter[1]),
               (depth + rise + jitter[2], -sign * lateral + jitter[3])]
        return pts
    return pts if leftward else pts[::-1]


def arm_preset(seed: int, fps: float, width: int, height: int) -> list[VideoSpec]:
    half_fov = math.tan(math.radians(DEFAULT_HFOV_DEG) / 2)
    specs = []
    index = 0
    for k in range(ARM_VIDEOS_PER_CELL):
        for environment in ARM_ENVIRONMENTS:
            for kind in ARM_TRAJECTORY_TYPES:
                for depth_name, depth in ARM_DEPTHS.items():
                    rng, video_seed = _video_rng(seed, 1, index)
                    index += 1
                    pts = _arm_path(kind, depth, leftward=k % 2 == 0, half_fov=half_fov, rng=rng)
                    (sx, sy), (nx, ny) = pts[0], pts[1]
                    yaw = math.atan2(ny - sy, nx - sx) + rng.uniform(-0.15, 0.15)
                    specs.append(VideoSpec(
                        path=f'{environment}/{kind}/{kind}_{depth_name}_{k}.avi', environment=environment,
                        trajectory_type=kind, start=(sx, sy, yaw), waypoints=tuple(pts[1:]),
                        gains=PIDGains.sample(rng), seed=video_seed, fps=fps, width=width, height=height,
                        max_duration=16.0, depth=depth))
    return specs


PRESETS: dict[str, Callable[[int, float, int, int], Sequence[VideoSpec | EgoVideoSpec]]] = {
    'paper': paper_preset,
    'arm': arm_preset,
    'ego': ego_preset,
}
PRESET_FPS = {'ego': EGO_FPS}   # the others: 30, the ARM dataset's


def preset_specs(name: str, seed: int, fps: float | None = None, size: tuple[int, int] = (320, 240),
                 limit: int | None = None, max_duration: float | None = None,
                 ) -> list[VideoSpec | EgoVideoSpec]:
    """The videos of preset `name` (presets joined by `+`: each one's videos in turn); `limit` keeps the first N
    (of one preset, they cover every cell before repeating one), `max_duration` shortens every video (quick tests)."""
    parts = name.split('+')
    unknown = [part for part in parts if part not in PRESETS]
    if unknown or len(set(parts)) < len(parts):
        raise PresetError(f'unknown or repeated preset {name!r}: choose one of {", ".join(sorted(PRESETS))}, or '
                          "several joined by '+'") from None
    if (fps is not None and fps <= 0) or size[0] < 16 or size[1] < 16:
        raise PresetError(f'fps must be > 0 and the size at least 16x16 (got fps={fps}, size={size[0]}x{size[1]})')
    specs: list[VideoSpec | EgoVideoSpec] = [
        spec for part in parts
        for spec in PRESETS[part](seed, PRESET_FPS.get(part, 30.0) if fps is None else fps, size[0], size[1])]
    if limit is not None:
        specs = specs[:max(limit, 0)]
    if max_duration is not None:
        specs = [replace(s, max_duration=max_duration) for s in specs]
    return specs
