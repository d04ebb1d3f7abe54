#!/usr/bin/env python3
"""Closed-loop benchmark: do PROM-Net's predicted frames help an MPC avoid a moving robot, compared with simpler
obstacle predictors? Same seeded SimEnv episodes for every policy; no ROS (the same cores the nodes run).

Each episode: the ego robot (prom_sim's camera on it: 0.3 m high, pitched 8° down, moving with the robot) starts at
the origin facing +x, a goal ~3.5 m ahead, one or more robots crossing its path under PID, timed to meet it. Each
0.1 s control step a policy turns the newest camera frame into (v, omega):

- `mpc_prom_net`: the camera stream converted and resampled to the model's frame period exactly as the
  prom_predictor node does (`stream.decode_image`, `to_model_input`, `FrameStream`), the window of the last n_in
  frames run through the node's ONNX Runtime backend (`inference.load_backend`), the predicted frames turned into
  mono8 as the node publishes them (`filmstrip.to_mono8`) and handed to `MpcPlanner` with its `prom_net` obstacle
  predictor (foreground in the predicted frames → floor points → cost maps).
- `mpc_prom_net_step_bg` (diagnostic): the same predictions, with one foreground background per predicted step
  instead of mpc_planner's single one from step 0 (`StepBackgroundPredictor` below), to tell a network whose frames
  drift in brightness along the horizon from one whose frames say nothing useful.
- `mpc_constant_velocity`: the same planner with the `constant_velocity` predictor on the same model-size frames.
- `mpc_oracle`: the same planner with the crossers' ground-truth future (SimEnv.future_poses) at the prediction's
  future times: an upper bound for any predictor.
- `mpc_oracle_in_view`: the same, but only for crossers the camera sees now (any part within its horizontal field
  of view): what a perfect predictor working from the camera could know.
- `mpc_blind`: the same planner with no obstacle critics (goal, smoothness, prefer_forward only).
- `straight`: 0.25 m/s, steering to the goal, ignoring everything.

All MPC policies get a prediction on the same cadence (one per new model tick, once n_in frames are buffered), so
they start and replan at the same times; only where the obstacles come from differs. The world waits while the
network runs (no latency is modelled), and the planner dead-reckons its own commands as the node does (no odometry).

    source scripts/env.sh && python scripts/bench/closed_loop.py            # ~3 min on 2 busy cores
    python scripts/bench/closed_loop.py --episodes 20 --model models/prom_net_paper/card.json

Writes docs/results/closed_loop.json and docs/results/closed_loop.md.
"""
from __future__ import annotations

import argparse
import datetime
import json
import math
import multiprocessing
import shlex
import sys
import tempfile
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Protocol

import cv2
import numpy as np
from mpc_planner.camera import CameraModel
from mpc_planner.config import ALL_CRITICS, PlannerConfig
from mpc_planner.data import CameraFrame, ObstacleForecast, PredictedFrames
from mpc_planner.foreground import BackgroundModel, foreground_mask, ground_contacts
from mpc_planner.obstacles import MIN_BACKGROUND_FRAMES, ObstaclePredictor, OraclePredictor, make_predictor
from mpc_planner.optimizer import relative_pose
from mpc_planner.planner import MpcPlanner
from prom_common.cli import run_cli
from prom_common.errors import ConfigError
from prom_predictor.config import PredictorConfig
from prom_predictor.filmstrip import to_mono8
from prom_predictor.inference import Backend, load_backend
from prom_predictor.model_card import ModelCard, load_card
from prom_predictor.stream import FrameStream, decode_image, to_model_input
from prom_sim.env import SimEnv, SimEnvConfig
from prom_sim.scene import BASE_RADIUS

# Intel IPP's distance transform (behind mpc_planner's cost maps) rounds differently from call to call (~1e-6 on
# the same input, depending on buffer alignment), and MPPI in the loop amplifies that into different episodes;
# OpenCV's own implementation is repeatable. Set on import, so spawned workers get it too.
cv2.ipp.setUseIPP(False)

REPO = Path(__file__).resolve().parents[2]
SHIPPED_MODEL = REPO / 'models' / 'prom_net_paper' / 'card.json'
DEFAULT_OUT = REPO / 'docs' / 'results' / 'closed_loop.json'
DOC = REPO / 'docs' / 'closed_loop.md'
RESULTS_BEGIN, RESULTS_END = '<!-- closed_loop results -->', '<!-- /closed_loop results -->'
STRAIGHT_SPEED = 0.25  # m/s, the speed the crossers are timed against
# The node's planner settings (PlannerConfig defaults: 2000 samples, all critics, prom_sim's camera mounting), with
# the speed limits of the simulated robot.
BLIND_CRITICS = ['goal', 'smoothness', 'prefer_forward']


@dataclass(frozen=True)
class BenchConfig:
    episodes: int = 6
    seed: int = 0
    crossers: int = 1
    environment: str = 'sim_lab'
    width: int = 320          # the node's camera (prom_sim default), resized to the model's size as in the node
    height: int = 240
    max_steps: int = 250      # 25 s: straight needs 14 s, a planner that yields needs more
    threads: int = 1          # ONNX Runtime intra-op threads
    without_critics: tuple[str, ...] = ()  # critics left out of every MPC policy (an ablation; blind has none anyway)


# ---- policies ---------------------------------------------------------------------------------------------------
class Policy(Protocol):
    name: str

    def reset(self, env: SimEnv, info: dict[str, Any]) -> None:
        """A new episode has started (info from env.reset)."""

    def act(self, env: SimEnv, obs: np.ndarray, info: dict[str, Any]) -> tuple[float, float]:
        """(v m/s, omega rad/s) for the next control period, from the newest frame (and, for the oracle, env)."""


def steer_to_goal(info: dict[str, Any]) -> float:
    x, y, yaw = info['ego_pose']
    gx, gy = info['goal']
    error = math.atan2(gy - y, gx - x) - yaw
    return float(np.clip(2.0 * math.atan2(math.sin(error), math.cos(error)), -1.5, 1.5))


class StraightPolicy:
    name = 'straight'

    def reset(self, env: SimEnv, info: dict[str, Any]) -> None:
        pass

    def act(self, env: SimEnv, obs: np.ndarray, info: dict[str, Any]) -> tuple[float, float]:
        return STRAIGHT_SPEED, steer_to_goal(info)


class MpcPolicy:
    """MpcPlanner in the loop, fed one prediction per model tick. `obstacles`: prom_net | constant_velocity |
    oracle | oracle_in_view | blind."""

    def __init__(self, obstacles: str, card: ModelCard, backend: Backend | None, env_config: SimEnvConfig,
                 without_critics: tuple[str, ...] = ()) -> None:
        self.name = f'mpc_{obstacles}'
        self.obstacles = obstacles
        self.card = card
        self.backend = backend
        self.settings = PlannerConfig(horizon=card.n_out, latent_shape=list(card.latent_shape),
                                      frame_encoding='mono8' if card.channels == 1 else 'rgb8',
                                      vx_max=env_config.v_max, wz_max=min(PlannerConfig().wz_max,
                                                                          env_config.omega_max))
        if obstacles == 'blind':
            self.settings = replace(self.settings, critics=BLIND_CRITICS)
        self.settings = replace(self.settings, critics=[c for c in self.settings.critics if c not in without_critics])
        if obstacles.startswith('prom_net') and backend is None:
            raise ConfigError('mpc_prom_net needs an inference backend')
        self.planner = MpcPlanner(self.settings)
        self.stream = FrameStream(card.n_in, card.frame_period, PredictorConfig().max_gap)
        self.blank = np.zeros((card.n_out, card.height, card.width), np.uint8)   # (K, H, W) for timing-only
        self.latent = np.zeros(card.latent_shape, np.float32)

    def reset(self, env: SimEnv, info: dict[str, Any]) -> None:
        gx, gy = info['goal']   # world frame = the ego's start frame (it starts at the origin facing +x)
        cam = env.camera        # the planner's camera mounting is the simulated one (0.3 m high, 8° down)
        config = replace(self.settings, goal_x=float(gx), goal_y=float(gy), camera_height=cam.position[2],
                         camera_pitch=math.radians(cam.pitch_deg), camera_x_offset=cam.position[0])
        predictor: ObstaclePredictor
        if self.obstacles in ORACLES + ('blind',):
            predictor = OraclePredictor(config)
        elif self.obstacles == 'prom_net_step_bg':
            predictor = StepBackgroundPredictor(config)
        else:
            predictor = make_predictor(self.obstacles, config)
        self.planner = MpcPlanner(config, predictor)
        self.planner.set_camera(cam.K.ravel(), cam.width, cam.height)
        self.stream.reset()
        self.forecast_log: list[tuple[float, np.ndarray, ObstacleForecast]] = []

    def act(self, env: SimEnv, obs: np.ndarray, info: dict[str, Any]) -> tuple[float, float]:
        card, now = self.card, float(info['time'])
        h, w = obs.shape[:2]
        image = decode_image('rgb8', h, w, w * 3, obs.tobytes())                          # (H, W, 3) in [0, 1]
        frame = to_model_input(image, card.channels, card.height, card.width)             # (C, h, w)
        window = self.stream.push(round(now * 1e9), frame).window
        if self.obstacles == 'constant_velocity':   # the frames the network sees, as mono8
            self.planner.observe(CameraFrame(now, to_mono8(frame[None])[0]))
        if window is not None:
            stamp = window.stamp_ns / 1e9
            if self.obstacles.startswith('prom_net'):
                assert self.backend is not None
                predicted, latent = self.backend.predict(window.frames)                 # (1, K, C, h, w), (1, ...)
                frames, latent_state = to_mono8(predicted[0]), latent[0]
            else:
                frames, latent_state = self.blank, self.latent
                if self.obstacles in ORACLES:
                    self._set_oracle_future(env, info, in_view_only=self.obstacles == 'oracle_in_view')
            self.planner.on_prediction(PredictedFrames(stamp, card.frame_period, frames, latent_state, card.id), now)
            if self.planner.forecast is not None and self.obstacles != 'blind':
                # the points are in the robot frame at planner.forecast_pose (start frame = world frame here)
                self.forecast_log.append((stamp, self.planner.forecast_pose.copy(), self.planner.forecast))
        return self.planner.step(now).command

    def _set_oracle_future(self, env: SimEnv, info: dict[str, Any], in_view_only: bool) -> None:
        """Crossers' true poses at stamp + k·frame_period, k = 1..K, in the ego frame now (what a perfect
        predictor would report); with `in_view_only`, only those the camera sees now."""
        future = env.future_poses(self.card.n_out, period=self.card.frame_period)       # (M, K, 3) world
        ego = np.asarray(info['ego_pose'], dtype=np.float64)
        if in_view_only:
            half_fov = math.radians(env.camera.hfov_deg) / 2
            future = future[[in_view(relative_pose(p, ego)[:2], half_fov) for p in info['crosser_poses']]]
        centres = np.stack([[relative_pose(p, ego)[:2] for p in crosser] for crosser in future], axis=1) \
            if len(future) else np.zeros((self.card.n_out, 0, 2))                        # (K, M, 2)
        assert isinstance(self.planner.predictor, OraclePredictor)
        self.planner.predictor.set_future(centres, np.full(len(future), BASE_RADIUS))


def in_view(xy: np.ndarray, half_fov: float) -> bool:
    """Whether any part of a robot (a BASE_RADIUS circle) centred at xy in the ego frame is within ±half_fov of
    straight ahead."""
    distance = float(np.hypot(*xy))
    if distance <= BASE_RADIUS:
        return True
    return abs(math.atan2(xy[1], xy[0])) - math.asin(BASE_RADIUS / distance) <= half_fov


class StepBackgroundPredictor:
    """Diagnostic variant of mpc_planner's `prom_net` predictor (not in the planner): one background per predicted
    step k (median of frame k over the recent predictions) instead of one from frame 0 for all k, so a brightness
    drift of the network's frames along the horizon is not taken for obstacles. Otherwise the same steps: foreground
    mask → ground contacts → floor points, area growth relative to step 0."""

    name = 'prom_net_step_bg'

    def __init__(self, config: PlannerConfig) -> None:
        self.config = config
        self.backgrounds = [BackgroundModel(config.background_frames) for _ in range(config.horizon)]

    def observe(self, frame: CameraFrame, camera: CameraModel | None) -> None:
        pass

    def forecast(self, prediction: PredictedFrames, camera: CameraModel) -> ObstacleForecast | None:
        frames = prediction.frames                                   # (K, H, W)
        K, H, W = frames.shape
        for k in range(K):
            self.backgrounds[k].update(frames[k])
        if len(self.backgrounds[0]) < min(MIN_BACKGROUND_FRAMES, self.config.background_frames):
            return None
        cam = camera.scaled_to(W, H)
        points, areas, bearings = [], np.zeros(K), np.zeros(K)
        for k in range(K):
            background = self.backgrounds[k].estimate()
            assert background is not None
            mask = foreground_mask(frames[k], background, self.config.foreground_threshold,
                                   self.config.min_blob_pixels)
            areas[k] = mask.sum()
            if areas[k]:
                bearings[k] = float(cam.bearing_of_column(np.array([np.nonzero(mask)[1].mean()]))[0])
            floor = cam.pixel_to_floor(ground_contacts(mask))
            points.append(floor[np.isfinite(floor).all(axis=1)])
        growth = np.clip((areas - areas[0]) / max(areas[0], 0.01 * H * W), 0.0, None)
        return ObstacleForecast(prediction.stamp, prediction.frame_period, points, growth, bearings)


ORACLES = ('oracle', 'oracle_in_view')
POLICIES = ('mpc_prom_net', 'mpc_prom_net_step_bg', 'mpc_constant_velocity', 'mpc_oracle_in_view', 'mpc_oracle',
            'mpc_blind', 'straight')


def make_policy(name: str, card: ModelCard, backend: Backend | None, env_config: SimEnvConfig,
                without_critics: tuple[str, ...] = ()) -> Policy:
    if name == 'straight':
        return StraightPolicy()
    if name.startswith('mpc_') and name in POLICIES:
        return MpcPolicy(name[4:], card, backend, env_config, without_critics)
    raise ConfigError(f"unknown policy '{name}': choose from {', '.join(POLICIES)}")


# ---- episodes ---------------------------------------------------------------------------------------------------
@dataclass
class Episode:
    policy: str
    seed: int
    outcome: str                    # goal | collision | timeout
    time_s: float                   # simulated time at the end
    min_clearance_m: float          # closest footprint gap to any crosser (0 or less: touching)
    bearing_at_closest_deg: float   # where that crosser was then, seen from the ego (0 ahead, + left; the camera
                                    # sees ±50°): a collision beyond that came from outside the camera's view
    path_length_m: float
    final_distance_to_goal_m: float
    wall_s: float
    # per horizon step in HIT_STEPS: forecasts made while a crosser was in view within HIT_RANGE, and how many of
    # them put an obstacle point within HIT_MARGIN of that crosser's outline where it truly was k steps later
    forecast_chances: list[int] = field(default_factory=list)
    forecast_hits: list[int] = field(default_factory=list)

    @property
    def success(self) -> bool:
        return self.outcome == 'goal'


def closest_bearing(info: dict[str, Any]) -> float:
    """Bearing (degrees, left positive) of the nearest crosser from the ego; NaN without crossers."""
    crossers = np.asarray(info['crosser_poses'])
    if len(crossers) == 0:
        return math.nan
    ego = np.asarray(info['ego_pose'], dtype=np.float64)
    seen = np.array([relative_pose(c, ego)[:2] for c in crossers])          # (M, 2) in the ego frame
    x, y = seen[int(np.argmin(np.hypot(seen[:, 0], seen[:, 1])))]
    return math.degrees(math.atan2(y, x))


HIT_STEPS = (1, 5, 10)   # horizon steps the forecast is checked at (0.1, 0.5, 1 s ahead at the usual period)
HIT_MARGIN = 0.25        # m beyond the crosser's outline that still counts as "it said the crosser would be there"
HIT_RANGE = 3.0          # m: crossers farther away are out of the planner's cost map anyway


def forecast_hits(log: list[tuple[float, np.ndarray, ObstacleForecast]],
                  truth: dict[int, tuple[np.ndarray, np.ndarray]], dt: float, half_fov: float,
                  ) -> tuple[list[int], list[int]]:
    """(chances, hits) per HIT_STEPS: for each forecast and each crosser then in view, whether the forecast's
    points at step k come within HIT_MARGIN of the crosser's outline where it truly was k frame periods later.
    truth: control step index → (ego pose, crosser poses (M, 3)) in the world."""
    chances, hits = [0] * len(HIT_STEPS), [0] * len(HIT_STEPS)
    for stamp, pose, forecast in log:
        i = round(stamp / dt)
        if i not in truth:
            continue
        ego, crossers = truth[i]
        c, s = math.cos(pose[2]), math.sin(pose[2])
        for m, crosser in enumerate(crossers):
            seen = relative_pose(crosser, ego)[:2]
            if not (in_view(seen, half_fov) and np.hypot(*seen) <= HIT_RANGE):
                continue
            for j, k in enumerate(HIT_STEPS):
                later = i + round(k * forecast.frame_period / dt)
                if k > forecast.horizon or later not in truth:
                    continue
                points = forecast.points[k - 1]                                        # (P, 2) robot frame
                world = pose[:2] + points @ np.array([[c, s], [-s, c]])                # (P, 2) world
                gap = np.hypot(*(world - truth[later][1][m, :2]).T) if len(points) else np.array([np.inf])
                chances[j] += 1
                hits[j] += int(gap.min() <= BASE_RADIUS + HIT_MARGIN)
    return chances, hits


def run_episode(env: SimEnv, policy: Policy, seed: int, options: dict[str, Any] | None = None) -> Episode:
    """One episode of `policy` on `env.reset(seed=seed, options=options)` until the goal, a contact or max_steps."""
    start = time.perf_counter()
    obs, info = env.reset(seed=seed, options=options)
    policy.reset(env, info)
    clearance, bearing = math.inf, math.nan
    path, where = 0.0, np.asarray(info['ego_pose'][:2])
    dt = env.config.control_period
    truth = {round(info['time'] / dt): (np.asarray(info['ego_pose']), np.asarray(info['crosser_poses']))}
    while True:
        v, w = policy.act(env, obs, info)
        obs, _, terminated, truncated, info = env.step(np.array([v, w]))
        truth[round(info['time'] / dt)] = (np.asarray(info['ego_pose']), np.asarray(info['crosser_poses']))
        if float(info['min_clearance']) < clearance:
            clearance, bearing = float(info['min_clearance']), closest_bearing(info)
        path += float(np.hypot(*(info['ego_pose'][:2] - where)))
        where = np.asarray(info['ego_pose'][:2])
        if terminated or truncated:
            break
    outcome = 'collision' if info['collision'] else 'goal' if info.get('reached_goal') else 'timeout'
    log = getattr(policy, 'forecast_log', None)
    chances, hits = ([], []) if log is None else forecast_hits(log, truth, dt, math.radians(env.camera.hfov_deg) / 2)
    return Episode(policy.name, seed, outcome, round(float(info['time']), 2), round(clearance, 3),
                   round(bearing, 1), round(path, 3),
                   round(float(info['distance_to_goal']), 3), round(time.perf_counter() - start, 2), chances, hits)


def summarise(episodes: list[Episode]) -> dict[str, Any]:
    n = len(episodes)
    times = [e.time_s for e in episodes if e.success]
    mean = (lambda xs: round(float(np.mean(xs)), 3) if xs else None)   # noqa: E731
    return {'episodes': n, 'success_rate': round(sum(e.success for e in episodes) / n, 3),
            'collision_rate': round(sum(e.outcome == 'collision' for e in episodes) / n, 3),
            'timeout_rate': round(sum(e.outcome == 'timeout' for e in episodes) / n, 3),
            'mean_time_to_goal_s': mean(times), 'mean_min_clearance_m': mean([e.min_clearance_m for e in episodes]),
            'mean_path_length_m': mean([e.path_length_m for e in episodes]),
            'forecast_hit_rate': forecast_rates(episodes),
            'wall_s': round(sum(e.wall_s for e in episodes), 1)}


def forecast_rates(episodes: list[Episode]) -> dict[str, Any] | None:
    """Hits / chances per horizon step over the episodes; None for a policy without forecasts."""
    if not any(sum(e.forecast_chances) for e in episodes):
        return None
    chances = np.sum([e.forecast_chances for e in episodes if e.forecast_chances], axis=0)
    hits = np.sum([e.forecast_hits for e in episodes if e.forecast_chances], axis=0)
    return {'chances': {f'h{k}': int(c) for k, c in zip(HIT_STEPS, chances, strict=True)},
            **{f'h{k}': round(float(h / c), 3) if c else None for k, h, c in zip(HIT_STEPS, hits, chances,
                                                                                  strict=True)}}


# ---- model ------------------------------------------------------------------------------------------------------
def resolve_model(model: str | None, scratch: Path) -> tuple[ModelCard, str]:
    """The model card to run and a note on where it came from. No --model and no shipped model yet → the copy-last
    fixture (prom_predictor.fixture_model) with the shipped model's contract, exported into `scratch`."""
    if model:
        return load_card(model), 'given with --model'
    if SHIPPED_MODEL.is_file():
        return load_card(SHIPPED_MODEL), 'the shipped model'
    from prom_predictor.fixture_model import write_fixture_model

    card = load_card(write_fixture_model(scratch / 'fixture', latent_shape=(32, 8, 8)))
    return card, ('FIXTURE: models/prom_net_paper is not shipped yet, so mpc_prom_net ran the copy-last fixture '
                  '(every predicted frame = the newest input frame), not PROM-Net')


class Runner:
    """One simulator, one inference backend and the policies, for running (policy, seed) episodes in one process."""

    def __init__(self, config: BenchConfig, card: ModelCard, policies: list[str]) -> None:
        self.env_config = SimEnvConfig(environment=config.environment, width=config.width, height=config.height,
                                       crossers=config.crossers, max_steps=config.max_steps)
        self.card = card
        self.without_critics = config.without_critics
        uses_network = any(p.startswith('mpc_prom_net') for p in policies)
        self.backend = load_backend('onnxruntime', card, config.threads) if uses_network else None
        self.env = SimEnv(self.env_config)
        self.policies: dict[str, Policy] = {}

    def episode(self, name: str, seed: int) -> Episode:
        if name not in self.policies:
            self.policies[name] = make_policy(name, self.card, self.backend, self.env_config, self.without_critics)
        return run_episode(self.env, self.policies[name], seed)

    def close(self) -> None:
        self.env.close()


_worker: Runner | None = None   # the Runner of a worker process


def _start_worker(config: BenchConfig, card_path: str, policies: list[str]) -> None:
    global _worker
    _worker = Runner(config, load_card(card_path), policies)


def _worker_episode(name: str, seed: int) -> Episode:
    assert _worker is not None
    return _worker.episode(name, seed)


def run(config: BenchConfig, card: ModelCard, policies: list[str], workers: int = 1,
        progress: Callable[[str], None] = lambda line: None) -> dict[str, list[Episode]]:
    """Every policy on seeds seed .. seed + episodes - 1. Each episode depends only on its policy and seed, so
    `workers` > 1 processes (one simulator each) give the same episodes as one."""
    jobs = [(name, seed) for name in policies for seed in range(config.seed, config.seed + config.episodes)]

    def report(episode: Episode) -> Episode:
        progress(f'{episode.policy:22s} seed {episode.seed:3d}: {episode.outcome:9s} t={episode.time_s:5.1f} s '
                 f'clearance {episode.min_clearance_m:+.2f} m ({episode.wall_s:.1f} s wall)')
        return episode

    if workers <= 1:
        runner = Runner(config, card, policies)
        try:
            done = [report(runner.episode(name, seed)) for name, seed in jobs]
        finally:
            runner.close()
    else:
        context = multiprocessing.get_context('spawn')   # a fresh GL context per process
        with ProcessPoolExecutor(workers, mp_context=context, initializer=_start_worker,
                                 initargs=(config, str(card.root / 'card.json'), policies)) as pool:
            futures = [pool.submit(_worker_episode, name, seed) for name, seed in jobs]
            done = [report(f.result()) for f in futures]
    return {name: [e for e in done if e.policy == name] for name in policies}


# ---- report -----------------------------------------------------------------------------------------------------
def markdown(result: dict[str, Any]) -> str:
    c = result['config']
    lines = [f"Closed loop, {c['episodes']} episodes (seeds {c['seeds']}), {c['environment']}, {c['crossers']} "
             f"crossing robot(s), ego camera {c['camera']}; model `{result['model']['id']}` "
             f"({result['model']['note']}).", '',
             '| policy | success | collision | timeout | mean time to goal (s) | mean min clearance (m) '
             '| mean path (m) |', '|---|---|---|---|---|---|---|']
    fmt = (lambda v: '–' if v is None else f'{v:.2f}')   # noqa: E731
    for name, p in result['policies'].items():
        s = p['summary']
        lines.append(f"| `{name}` | {s['success_rate']:.0%} | {s['collision_rate']:.0%} | {s['timeout_rate']:.0%} "
                     f"| {fmt(s['mean_time_to_goal_s'])} | {fmt(s['mean_min_clearance_m'])} "
                     f"| {fmt(s['mean_path_length_m'])} |")
    rated = {name: p['summary']['forecast_hit_rate'] for name, p in result['policies'].items()
             if p['summary']['forecast_hit_rate']}
    if rated:
        lines += ['', f'Forecasts made while a crosser was in view (within {HIT_RANGE:g} m): how often step k put an '
                  f'obstacle within {HIT_MARGIN} m of where the crosser truly was k frames later:', '',
                  '| policy | ' + ' | '.join(f'k = {k}' for k in HIT_STEPS) + ' |', '|---|' + '---|' * len(HIT_STEPS)]
        for name, rate in rated.items():
            cells = ['–' if rate[f'h{k}'] is None else f"{rate[f'h{k}']:.0%} of {rate['chances'][f'h{k}']}"
                     for k in HIT_STEPS]
            lines.append(f'| `{name}` | ' + ' | '.join(cells) + ' |')
    seeds = [e['seed'] for e in next(iter(result['policies'].values()))['episodes']]
    lines += ['', 'Per episode: G goal, C collision, T timeout; the closest footprint gap to a crosser (m); for a '
              "collision, the crosser's bearing then (the camera sees ±50°).", '',
              '| policy | ' + ' | '.join(f'seed {s}' for s in seeds) + ' |', '|---|' + '---|' * len(seeds)]
    for name, p in result['policies'].items():
        cells = [f"{e['outcome'][0].upper()} {e['min_clearance_m']:+.2f}"
                 + (f" @{e['bearing_at_closest_deg']:+.0f}°" if e['outcome'] == 'collision' else '')
                 for e in p['episodes']]
        lines.append(f'| `{name}` | ' + ' | '.join(cells) + ' |')
    lines += ['', f"Command: `{result['command']}` ({result['date']}, {result['wall_s']} s wall). "
              f"Few episodes: each is {100 / c['episodes']:.0f} percentage points of a rate."]
    return '\n'.join(lines) + '\n'


def update_doc(doc: Path, table: str) -> None:
    """Put the results table between the markers of `doc` (so the doc always shows the committed JSON)."""
    if not doc.is_file():
        return
    text = doc.read_text()
    if RESULTS_BEGIN in text and RESULTS_END in text:
        head, rest = text.split(RESULTS_BEGIN, 1)
        doc.write_text(f'{head}{RESULTS_BEGIN}\n{table}{RESULTS_END}{rest.split(RESULTS_END, 1)[1]}')


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--model', default=None, help='model card (default: the shipped models/prom_net_paper, '
                        'or the copy-last fixture while none is shipped)')
    parser.add_argument('--episodes', type=int, default=BenchConfig.episodes)
    parser.add_argument('--seed', type=int, default=BenchConfig.seed, help='first seed; episodes use seed, seed+1..')
    parser.add_argument('--crossers', type=int, default=BenchConfig.crossers)
    parser.add_argument('--max-steps', type=int, default=BenchConfig.max_steps, help='0.1 s steps per episode')
    parser.add_argument('--policies', default=','.join(POLICIES),
                        help='comma-separated subset of ' + ', '.join(POLICIES))
    parser.add_argument('--threads', type=int, default=BenchConfig.threads, help='ONNX Runtime threads per worker')
    parser.add_argument('--workers', type=int, default=1,
                        help='processes running episodes in parallel (same results; use 2 on an idle 2-core machine)')
    parser.add_argument('--without-critics', default='', metavar='A,B',
                        help='leave these mpc_planner critics out of every MPC policy (an ablation, e.g. area_growth)')
    parser.add_argument('--out', default=str(DEFAULT_OUT),
                        help='JSON result; the Markdown table goes beside it (.md), and into docs/closed_loop.md '
                        'when this is the default')
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.max_steps < 1:
        raise ConfigError('--episodes and --max-steps must be at least 1')
    policies = [p.strip() for p in args.policies.split(',') if p.strip()]
    unknown = [p for p in policies if p not in POLICIES]
    if unknown:
        raise ConfigError(f"unknown policy {', '.join(unknown)}: choose from {', '.join(POLICIES)}")
    without = tuple(c.strip() for c in args.without_critics.split(',') if c.strip())
    unknown = [c for c in without if c not in ALL_CRITICS]
    if unknown:
        raise ConfigError(f"--without-critics: unknown {', '.join(unknown)}; choose from {', '.join(ALL_CRITICS)}")
    config = BenchConfig(episodes=args.episodes, seed=args.seed, crossers=args.crossers, max_steps=args.max_steps,
                         threads=args.threads, without_critics=without)
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix='closed_loop-') as scratch:
        card, note = resolve_model(args.model, Path(scratch))
        print(f'model {card.id}: {note}', flush=True)
        episodes = run(config, card, policies, args.workers, progress=lambda line: print(line, flush=True))
    result = {
        'benchmark': 'closed_loop',
        'date': datetime.datetime.now(datetime.UTC).strftime('%Y-%m-%d %H:%M UTC'),
        'command': shlex.join(['python', 'scripts/bench/closed_loop.py', *argv]),
        'model': {'id': card.id, 'name': card.name, 'fixture': card.name.startswith('fixture'), 'note': note,
                  'frame_period_s': card.frame_period, 'n_in': card.n_in, 'n_out': card.n_out},
        'config': {'environment': config.environment, 'crossers': config.crossers, 'episodes': config.episodes,
                   'seeds': f'{config.seed}..{config.seed + config.episodes - 1}',
                   'camera': f'{config.width}x{config.height} rgb8 on the moving ego, 0.3 m high, pitched 8° down',
                   'control_period_s': 0.1, 'max_steps': config.max_steps, 'straight_speed_mps': STRAIGHT_SPEED,
                   'onnxruntime_threads': config.threads, 'workers': args.workers,
                   'without_critics': list(config.without_critics)},
        'policies': {name: {'summary': summarise(rows), 'episodes': [{**vars(e), 'success': e.success} for e in rows]}
                     for name, rows in episodes.items()},
        'wall_s': round(time.perf_counter() - started, 1),
    }
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1) + '\n')
    out.with_suffix('.md').write_text(markdown(result))
    if out.resolve() == DEFAULT_OUT.resolve():
        update_doc(DOC, markdown(result))
    print(markdown(result))
    return 0


if __name__ == '__main__':
    sys.exit(run_cli(main))
