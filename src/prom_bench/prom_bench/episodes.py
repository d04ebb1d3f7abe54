"""Episodes of the closed-loop benchmark: run them (in parallel, resumable), measure them, summarise them.

Each episode depends only on its family, policy and seed, so any number of worker processes give the same episodes,
and a run that stops can be resumed from the per-episode lines it has written (JSON Lines).
"""
from __future__ import annotations

import json
import math
import multiprocessing
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from mpc_planner.config import PlannerConfig
from mpc_planner.data import ObstacleForecast
from mpc_planner.optimizer import relative_pose
from prom_common.errors import ConfigError
from prom_predictor.inference import Backend, load_backend
from prom_predictor.model_card import ModelCard, load_card
from prom_sim.env import SimEnv, SimEnvConfig
from prom_sim.robot import BASE_RADIUS
from prom_sim.scenarios import HALF_FOV, family, in_view

from prom_bench.policies import Policy, make_policy

# Intel IPP's distance transform (behind mpc_planner's cost maps) rounds differently from call to call (~1e-6 on
# the same input, depending on buffer alignment), and MPPI in the loop amplifies that into different episodes;
# OpenCV's own implementation is repeatable. Set on import, so spawned workers get it too.
cv2.ipp.setUseIPP(False)

HIT_STEPS = (1, 5, 10)   # horizon steps the forecast is checked at (0.1, 0.5, 1 s ahead at the usual period)
HIT_MARGIN = 0.25        # m beyond the crosser's outline that still counts as "it said the crosser would be there"
HIT_RANGE = 3.0          # m: crossers farther away are out of the planner's cost map anyway
OUT_OF_VIEW_DEG = math.degrees(HALF_FOV)   # a collision with the crosser's centre beyond this bearing: out of view


# The planner settings an episode log's name is relative to: mpc_planner's defaults when the logs were begun.
# `sim_lab-ahead.jsonl` holds episodes on these; `sim_lab-ahead-tracked-patience-3.jsonl` on today's defaults
# (obstacle_extrapolation: tracked, detour_patience: 3, since 2026-12-24).
# mpc_planner's obstacle_extrapolation values, from its parameter's own declaration
EXTRAPOLATIONS: tuple[str, ...] = next(f.metadata['param'].choices for f in fields(PlannerConfig)
                                       if f.name == 'obstacle_extrapolation')

LOG_REFERENCE: dict[str, Any] = {'obstacle_extrapolation': 'constant_velocity', 'background_compensation': False,
                                 'min_obstacle_height': 0.0, 'detour_patience': 0.0}


@dataclass(frozen=True)
class BenchConfig:
    family: str = 'ahead'
    episodes: int = 100
    seed: int = 0
    environment: str = 'sim_lab'
    width: int = 320          # the node's camera (prom_sim default), resized to the model's size as in the node
    height: int = 240
    max_steps: int = 300      # 30 s: straight needs 14 s, a planner that yields needs more
    threads: int = 1          # ONNX Runtime intra-op threads
    without_critics: tuple[str, ...] = ()  # critics left out of every MPC policy (an ablation)
    ego_model: str = ''       # mpc_prom_net_ego's model: the card of an ego-motion-aware PROM-Net (`export`)
    fallback: bool = True     # the frame sources' fallback_to_copy_last (the predictor node's default: on)
    extrapolation: str = PlannerConfig.obstacle_extrapolation   # every MPC policy's obstacle_extrapolation
    compensation: bool = PlannerConfig.background_compensation   # every MPC policy's background_compensation
    min_obstacle_height: float = PlannerConfig.min_obstacle_height   # every MPC policy's min_obstacle_height
    detour_patience: float = PlannerConfig.detour_patience   # every MPC policy's detour_patience

    @property
    def planner(self) -> dict[str, Any]:
        """The PlannerConfig fields every MPC policy gets from this configuration."""
        return {'obstacle_extrapolation': self.extrapolation, 'background_compensation': self.compensation,
                'min_obstacle_height': self.min_obstacle_height, 'detour_patience': self.detour_patience}

    @property
    def is_ablation(self) -> bool:
        """Whether the MPC policies run on anything but mpc_planner's defaults (and the node's fallback): such
        episodes are logged apart (log_name) and kept out of the default results."""
        return self.planner != BenchConfig().planner or bool(self.without_critics) or not self.fallback

    def check_out(self, out: str | Path, default: Path) -> None:
        """ConfigError when this is an ablation and `out` is `default`, the results file of the defaults only."""
        if self.is_ablation and Path(out).resolve() == default.resolve():
            raise ConfigError(f"{default.name} holds the planner's defaults only: give this ablation its own --out "
                              '(e.g. docs/results/<what it changes>.json)')

    @property
    def log_name(self) -> str:
        """The episode log's file name: `<environment>-<family>`, and what differs from LOG_REFERENCE (fixed, so a
        change of the planner's defaults does not change what a log holds)."""
        ref = LOG_REFERENCE
        return (f'{self.environment}-{self.family}'
                + ('-without-' + '-'.join(self.without_critics) if self.without_critics else '')
                + ('' if self.fallback else '-no-fallback')
                + ('' if self.extrapolation == ref['obstacle_extrapolation'] else f'-{self.extrapolation}')
                + ('' if self.compensation == ref['background_compensation'] else
                   '-compensated' if self.compensation else '-uncompensated')
                + ('' if self.min_obstacle_height == ref['min_obstacle_height'] else
                   f'-min-height-{self.min_obstacle_height:g}')
                + ('' if self.detour_patience == ref['detour_patience'] else
                   f'-patience-{self.detour_patience:g}')
                + '.jsonl')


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
    family: str = ''
    # per horizon step, the share of predictions whose frame the predictor's fallback held from the last input
    # (copy-last, where it had scored better than the model); [] for a policy without a predictor
    held_last: list[float] = field(default_factory=list)
    # per horizon step in HIT_STEPS, over every forecast: its obstacle points within HIT_RANGE of the ego, and how
    # many of them lie within HIT_MARGIN of a crosser's outline where it truly was k steps later (the rest are
    # phantoms, which make a planner brake or detour)
    forecast_points: list[int] = field(default_factory=list)
    forecast_points_near: list[int] = field(default_factory=list)
    # the card id (name + weight hash) of the model whose frames the policy planned on; '' for a policy without one.
    # A log's episodes of another model are another experiment: a run redoes them, a report leaves them out.
    model_id: str = ''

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


def forecast_hits(log: list[tuple[float, np.ndarray, ObstacleForecast]],
                  truth: dict[int, tuple[np.ndarray, np.ndarray]], dt: float, half_fov: float,
                  ) -> tuple[list[int], list[int]]:
    """(chances, hits) per HIT_STEPS: for each forecast and each crosser then in view, whether the forecast's
    points at step k come within HIT_MARGIN of the crosser's outline where it truly was k frame periods later.
    log: (stamp, world pose of the forecast's frame, forecast); truth: control step → (ego pose, crosser poses)."""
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


def forecast_precision(log: list[tuple[float, np.ndarray, ObstacleForecast]],
                       truth: dict[int, tuple[np.ndarray, np.ndarray]], dt: float) -> tuple[list[int], list[int]]:
    """(points, near) per HIT_STEPS: of each forecast's obstacle points at step k within HIT_RANGE of the ego, how
    many come within HIT_MARGIN of any crosser's outline where it truly was k frame periods later."""
    points_in, near = [0] * len(HIT_STEPS), [0] * len(HIT_STEPS)
    for stamp, pose, forecast in log:
        i = round(stamp / dt)
        c, s = math.cos(pose[2]), math.sin(pose[2])
        for j, k in enumerate(HIT_STEPS):
            later = i + round(k * forecast.frame_period / dt)
            if k > forecast.horizon or later not in truth or i not in truth:
                continue
            points = forecast.points[k - 1]                                            # (P, 2) robot frame
            points = points[np.hypot(points[:, 0], points[:, 1]) <= HIT_RANGE] if len(points) else points
            if len(points) == 0:
                continue
            world = pose[:2] + points @ np.array([[c, s], [-s, c]])                    # (P, 2) world
            crossers = truth[later][1]
            points_in[j] += len(points)
            if len(crossers):
                gap = np.hypot(world[:, None, 0] - crossers[None, :, 0], world[:, None, 1] - crossers[None, :, 1])
                near[j] += int((gap.min(axis=1) <= BASE_RADIUS + HIT_MARGIN).sum())
    return points_in, near


def run_episode(env: SimEnv, policy: Policy, seed: int, options: dict[str, Any] | None = None,
                hold_s: float = 0.0) -> Episode:
    """One episode of `policy` on `env.reset(seed=seed, options=options)` until the goal, a contact or max_steps.
    For the first `hold_s` seconds the ego is held still (the policy still sees every frame)."""
    start = time.perf_counter()
    obs, info = env.reset(seed=seed, options=options)
    policy.reset(env, info)
    clearance, bearing = math.inf, math.nan
    path, where = 0.0, np.asarray(info['ego_pose'][:2])
    dt = env.config.control_period
    truth = {round(info['time'] / dt): (np.asarray(info['ego_pose']), np.asarray(info['crosser_poses']))}
    while True:
        v, w = policy.act(env, obs, info)
        if info['time'] < hold_s - 1e-9:
            v, w = 0.0, 0.0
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
    points, near = ([], []) if log is None else forecast_precision(log, truth, dt)
    held = getattr(policy, 'held_last', None)
    return Episode(policy.name, seed, outcome, round(float(info['time']), 2), round(clearance, 3),
                   round(bearing, 1), round(path, 3), round(float(info['distance_to_goal']), 3),
                   round(time.perf_counter() - start, 2), chances, hits,
                   held_last=[] if not held else [round(float(h), 3) for h in np.mean(held, axis=0)],
                   forecast_points=points, forecast_points_near=near)


def wilson(successes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """Wilson score interval (95 % by default) of a binomial rate."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def collided_out_of_view(outcome: str, bearing_deg: float) -> bool:
    """A collision with the crosser's centre beyond the camera's half field of view at the closest approach."""
    return outcome == 'collision' and abs(bearing_deg) > OUT_OF_VIEW_DEG


def summarise(episodes: list[Episode]) -> dict[str, Any]:
    n = len(episodes)
    times = [e.time_s for e in episodes if e.success]
    mean = (lambda xs: round(float(np.mean(xs)), 3) if xs else None)   # noqa: E731
    counts = {o: sum(e.outcome == o for e in episodes) for o in ('goal', 'collision', 'timeout')}
    rate = (lambda o: round(counts[o] / n, 3))   # noqa: E731
    interval = (lambda o: [round(v, 3) for v in wilson(counts[o], n)])   # noqa: E731
    return {'episodes': n, 'success_rate': rate('goal'), 'success_95': interval('goal'),
            'collision_rate': rate('collision'), 'collision_95': interval('collision'),
            'timeout_rate': rate('timeout'),
            'collisions_out_of_view': sum(collided_out_of_view(e.outcome, e.bearing_at_closest_deg) for e in episodes),
            'mean_time_to_goal_s': mean(times), 'mean_min_clearance_m': mean([e.min_clearance_m for e in episodes]),
            'mean_path_length_m': mean([e.path_length_m for e in episodes]),
            'forecast_hit_rate': forecast_rates(episodes),
            'forecast_precision': precision(episodes),
            'held_last_share': held_share(episodes),
            'wall_s': round(sum(e.wall_s for e in episodes), 1)}


def held_share(episodes: list[Episode]) -> list[float] | None:
    """Per horizon step, the mean share of frames the predictor's fallback held from the last input; None for a
    policy without a predictor (or episodes logged before it was recorded)."""
    rows = [e.held_last for e in episodes if e.held_last]
    return [round(float(v), 3) for v in np.mean(rows, axis=0)] if rows else None


def forecast_rates(episodes: list[Episode]) -> dict[str, Any] | None:
    """Hits / chances per horizon step over the episodes; None for a policy without forecasts."""
    if not any(sum(e.forecast_chances) for e in episodes):
        return None
    chances = np.sum([e.forecast_chances for e in episodes if e.forecast_chances], axis=0)
    hits = np.sum([e.forecast_hits for e in episodes if e.forecast_chances], axis=0)
    return {'chances': {f'h{k}': int(c) for k, c in zip(HIT_STEPS, chances, strict=True)},
            **{f'h{k}': round(float(h / c), 3) if c else None for k, h, c in zip(HIT_STEPS, hits, chances,
                                                                                  strict=True)}}


def precision(episodes: list[Episode]) -> dict[str, Any] | None:
    """Per horizon step, the share of forecast obstacle points (within HIT_RANGE) that were near a real crosser;
    None without forecast points (or for episodes logged before it was recorded)."""
    rows = [e for e in episodes if e.forecast_points]
    if not rows:
        return None
    points = np.sum([e.forecast_points for e in rows], axis=0)
    near = np.sum([e.forecast_points_near for e in rows], axis=0)
    return {'points': {f'h{k}': int(p) for k, p in zip(HIT_STEPS, points, strict=True)},
            **{f'h{k}': round(float(n / p), 3) if p else None for k, n, p in zip(HIT_STEPS, near, points,
                                                                                 strict=True)}}


class Runner:
    """One simulator of a family, one inference backend and the policies, for running (policy, seed) episodes in
    one process."""

    def __init__(self, config: BenchConfig, card: ModelCard, policies: list[str]) -> None:
        self.family = family(config.family)
        self.env_config = SimEnvConfig(environment=config.environment, width=config.width, height=config.height,
                                       crossers=self.family.crossers, max_steps=config.max_steps)
        self.card = card
        self.without_critics = config.without_critics
        self.fallback = config.fallback
        self.planner = config.planner
        uses_network = 'mpc_prom_net' in policies
        self.backend: Backend | None = load_backend('onnxruntime', card, config.threads) if uses_network else None
        self.ego: tuple[ModelCard, Backend] | None = None
        if 'mpc_prom_net_ego' in policies:
            ego_card = load_card(config.ego_model)
            self.ego = ego_card, load_backend('onnxruntime', ego_card, config.threads)
        self.env = SimEnv(self.env_config)
        self.policies: dict[str, Policy] = {}

    def episode(self, name: str, seed: int) -> Episode:
        if name not in self.policies:
            self.policies[name] = make_policy(name, self.card, self.backend, self.env_config, self.without_critics,
                                              self.ego, self.fallback, self.planner)
        scenario = self.family.make(seed)
        episode = run_episode(self.env, self.policies[name], seed, scenario.options, scenario.hold_s)
        episode.family = self.family.name
        episode.model_id = models_of([name], self.card, self.ego[0] if self.ego else None)[name]
        return episode

    def close(self) -> None:
        self.env.close()


_worker: Runner | None = None   # the Runner of a worker process


def _start_worker(config: BenchConfig, card_path: str, policies: list[str]) -> None:
    global _worker
    _worker = Runner(config, load_card(card_path), policies)


def _worker_episode(name: str, seed: int) -> Episode:
    assert _worker is not None
    return _worker.episode(name, seed)


def read_log(path: Path) -> Iterator[Episode]:
    """The episodes a run has written so far (a torn last line, from a run killed mid-write, is skipped)."""
    if not path.is_file():
        return
    for line in path.read_text().splitlines():
        try:
            row = json.loads(line)
            row.pop('success', None)
            yield Episode(**row)
        except (json.JSONDecodeError, TypeError):
            continue


def models_of(policies: list[str], card: ModelCard, ego: ModelCard | None) -> dict[str, str]:
    """policy → the id of the model it plans on: `card` for mpc_prom_net, `ego` for mpc_prom_net_ego, '' else."""
    return {p: card.id if p == 'mpc_prom_net' else ego.id if p == 'mpc_prom_net_ego' and ego else '' for p in policies}


def logged(log: Path | None, config: BenchConfig, models: dict[str, str]) -> dict[tuple[str, int], Episode]:
    """(policy, seed) → the log's episode of that policy on the family's seeds, planned on the model `models` names
    for it (episodes of another model are left out)."""
    seeds = range(config.seed, config.seed + config.episodes)
    return {(e.policy, e.seed): e for e in (read_log(log) if log else []) if e.family == config.family
            and e.seed in seeds and e.policy in models and e.model_id == models[e.policy]}


def run(config: BenchConfig, card: ModelCard, policies: list[str], workers: int = 1, log: Path | None = None,
        progress: Callable[[Episode], None] = lambda episode: None) -> dict[str, list[Episode]]:
    """Every policy on seeds seed .. seed + episodes - 1 of the family. With `log`, each finished episode is
    appended to it as a JSON line, and those already there (same family, same model) are not run again."""
    seeds = range(config.seed, config.seed + config.episodes)
    done = logged(log, config, models_of(policies, card, load_card(config.ego_model) if config.ego_model else None))
    jobs = [(name, seed) for name in policies for seed in seeds if (name, seed) not in done]
    if log is not None and log.is_file() and not log.read_bytes().endswith(b'\n') and log.stat().st_size:
        with log.open('a') as f:
            f.write('\n')   # end a line torn by a killed run, so the next episode starts a line of its own

    def finished(episode: Episode) -> None:
        done[(episode.policy, episode.seed)] = episode
        if log is not None:
            with log.open('a') as f:
                f.write(json.dumps({**asdict(episode), 'success': episode.success}) + '\n')
        progress(episode)

    if jobs and workers <= 1:
        runner = Runner(config, card, policies)
        try:
            for name, seed in jobs:
                finished(runner.episode(name, seed))
        finally:
            runner.close()
    elif jobs:
        context = multiprocessing.get_context('spawn')   # a fresh GL context per process
        with ProcessPoolExecutor(workers, mp_context=context, initializer=_start_worker,
                                 initargs=(config, str(card.root / 'card.json'), policies)) as pool:
            for future in as_completed([pool.submit(_worker_episode, name, seed) for name, seed in jobs]):
                finished(future.result())
    return {name: [done[(name, seed)] for seed in seeds] for name in policies}
