"""Cost terms of the MPPI optimiser, as in nav2_mppi_controller: each critic a small class that owns its settings and
adds a weighted cost for the whole batch at once.

A critic's settings are a `CriticConfig` next to its class; the planner's config registers the critic with one field
named after it (`goal: GoalConfig = critic(GoalCritic, GoalConfig)`), so its ROS parameters are `goal.enabled`,
`goal.cost_weight` and its own. A critic scores when it is named in `critics` and its `enabled` is true. Every
`score` is vectorised over the N samples: (K, N) arrays in (time-major), (N,) costs out, no loop over samples.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, fields
from functools import cached_property
from typing import TYPE_CHECKING, Any, Protocol, TypeVar

import numpy as np
from prom_common.params import param

from mpc_planner.data import ObstacleCostMap, ObstacleForecast, RobotState, Trajectories
from mpc_planner.errors import UnknownComponentError

if TYPE_CHECKING:
    from mpc_planner.config import PlannerConfig


@dataclass
class CriticData:
    """What the critics see in one cycle (Nav2's CriticData)."""
    batch: Trajectories               # rollouts in the robot frame now
    state: RobotState
    model_dt: float
    goal: np.ndarray                  # (2,) robot frame now
    forecast: ObstacleForecast | None
    cost_map: ObstacleCostMap | None
    forecast_x: np.ndarray            # (K, N) the rollouts in the robot frame at the forecast's stamp
    forecast_y: np.ndarray
    forecast_yaw: np.ndarray
    forecast_steps: np.ndarray        # (K,) intp: the cost-map layer (forecast step) matching each plan step's time
    path_start: np.ndarray            # (2,) robot frame now: where the straight path to the goal starts

    @cached_property
    def to_goal(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(K, N) x and y offsets from each rollout pose to the goal, and their length (shared by two critics)."""
        dx, dy = self.goal[0] - self.batch.x, self.goal[1] - self.batch.y
        return dx, dy, np.sqrt(dx * dx + dy * dy)    # np.hypot does not vectorise: 10× slower


class Critic(Protocol):
    def score(self, data: CriticData) -> np.ndarray:
        """(N,) weighted cost of each sample."""


@dataclass
class CriticConfig:
    """What every critic has, named as in Nav2: a run-time switch and the weight of its cost (each critic sets its
    own default)."""
    enabled: bool = field(default=True, metadata=param('The critic scores while true (if named in critics)'))
    cost_weight: float = field(default=1.0, metadata=param('Weight of the cost', min=0.0, max=1e4))


Settings = TypeVar('Settings', bound=CriticConfig)


def critic(cls: Callable[[Settings], Critic], config: Callable[[], Settings]) -> Settings:
    """A field of the planner's config that registers critic `cls` under the field's name, with its settings."""
    return field(default_factory=config, metadata={'critic': cls})


def registered(config_class: type) -> dict[str, Callable[[Any], Critic]]:
    """name → critic class, from the `critic(...)` fields of a config dataclass, in field order."""
    return {f.name: f.metadata['critic'] for f in fields(config_class) if 'critic' in f.metadata}


def make_critics(config: PlannerConfig) -> dict[str, Critic]:
    """name → critic, for those that score: named in `config.critics` (in that order) and `enabled`, each built from
    its own settings (`config.<name>`)."""
    registry = registered(type(config))
    unknown = [n for n in config.critics if n not in registry]
    if unknown:
        raise UnknownComponentError(f"critic(s) {', '.join(unknown)} not registered; choose from {', '.join(registry)}")
    return {n: registry[n](getattr(config, n)) for n in config.critics if getattr(config, n).enabled}


@dataclass
class GoalConfig(CriticConfig):
    cost_weight: float = field(default=20.0, metadata=param('Cost per metre of mean distance to the goal',
                                                            min=0.0, max=1e4))


class GoalCritic:
    """Goal progress: mean distance to the goal over the rollout (getting closer sooner costs less)."""

    def __init__(self, config: GoalConfig) -> None:
        self.config = config

    def score(self, data: CriticData) -> np.ndarray:
        return self.config.cost_weight * data.to_goal[2].mean(axis=0)


@dataclass
class ObstaclesConfig(CriticConfig):
    cost_weight: float = field(default=20.0, metadata=param(
        'Cost per unit of inflated obstacle cost summed over the horizon', min=0.0, max=1e4))
    collision_cost: float = field(default=1000.0, metadata=param(
        'Cost of a rollout that enters an obstacle (robot radius) at the matching time', min=0.0, max=1e7))
    near_goal_distance: float = field(default=0.5, metadata=param(
        'Within this distance of the goal only collisions cost, not the inflation (m; 0: off; as Nav2)',
        min=0.0, max=10.0))


class ObstaclesCritic:
    """Inflated obstacle cost at the matching future time, summed over the rollout; a rollout that enters an
    obstacle (inside the robot radius) also pays `collision_cost`. Within `near_goal_distance` of the goal only
    collisions count (as in Nav2), so a goal beside an obstacle can still be reached."""

    def __init__(self, config: ObstaclesConfig) -> None:
        self.config = config

    def score(self, data: CriticData) -> np.ndarray:
        if data.cost_map is None:
            return np.zeros(data.batch.x.shape[1])
        cost = data.cost_map.lookup(data.forecast_x, data.forecast_y, data.forecast_steps)   # (K, N)
        collides = (cost >= 1.0).any(axis=0)
        distance = data.to_goal[2]
        if self.config.near_goal_distance > 0 and distance.min() <= self.config.near_goal_distance:
            cost = np.where((distance <= self.config.near_goal_distance) & (cost < 1.0), np.float32(0.0), cost)
        return self.config.cost_weight * cost.sum(axis=0) + self.config.collision_cost * collides


@dataclass
class AreaGrowthConfig(CriticConfig):
    cost_weight: float = field(default=20.0, metadata=param(
        'Cost of driving toward an obstacle whose area grows in the predicted frames', min=0.0, max=1e4))


class AreaGrowthCritic:
    """The paper's reward, made to depend on the action: where the obstacles' area grows in the predicted frames,
    driving toward them (forward speed along their bearing) costs in proportion to the growth, so slowing down or
    turning away from a looming obstacle is what scores well."""

    def __init__(self, config: AreaGrowthConfig) -> None:
        self.config = config

    def score(self, data: CriticData) -> np.ndarray:
        if data.forecast is None or not data.forecast.area_growth.any():
            return np.zeros(data.batch.x.shape[1])
        steps = np.minimum(data.forecast_steps, data.forecast.horizon - 1)         # past the forecast: its last
        growth = data.forecast.area_growth[steps].astype(np.float32)[:, None]      # (K, 1)
        bearing = data.forecast.bearing[steps].astype(np.float32)[:, None]         # (K, 1)
        toward = np.maximum(np.cos(data.forecast_yaw - bearing), 0.0)              # (K, N)
        forward = np.maximum(data.batch.vx, 0.0)                                    # (K, N)
        return self.config.cost_weight * (growth * toward * forward).sum(axis=0) * data.model_dt


@dataclass
class PathAlignConfig(CriticConfig):
    cost_weight: float = field(default=10.0, metadata=param(
        'Cost per metre of mean lateral distance from the straight path to the goal', min=0.0, max=1e4))


class PathAlignCritic:
    """Stay near the straight path from where the goal was given to the goal: mean lateral distance from it. A
    detour costs, so yielding to a crosser (slowing, waiting) beats racing it sideways."""

    def __init__(self, config: PathAlignConfig) -> None:
        self.config = config

    def score(self, data: CriticData) -> np.ndarray:
        direction = data.goal - data.path_start
        length = float(np.hypot(*direction))
        if length < 1e-6:
            return np.zeros(data.batch.x.shape[1], dtype=np.float32)
        ux, uy = direction / length
        lateral = np.abs((data.batch.x - data.path_start[0]) * uy - (data.batch.y - data.path_start[1]) * ux)
        return self.config.cost_weight * lateral.mean(axis=0)


@dataclass
class GoalAngleConfig(CriticConfig):
    cost_weight: float = field(default=3.0, metadata=param('Cost per radian of mean heading error to the goal',
                                                           min=0.0, max=1e4))
    threshold_to_consider: float = field(default=0.3, metadata=param(
        'Nearer to the goal than this (m), the heading is free', min=0.0, max=10.0))


class GoalAngleCritic:
    """Face the goal: mean absolute angle between each rollout pose's heading and the direction to the goal, while
    farther than `threshold_to_consider` from it. Without it, a robot turned away by an avoidance reverses slowly
    toward the goal (every other cost is content with that) instead of turning round."""

    def __init__(self, config: GoalAngleConfig) -> None:
        self.config = config

    def score(self, data: CriticData) -> np.ndarray:
        b = data.batch
        dx, dy, distance = data.to_goal                                                   # (K, N) each
        far = distance > self.config.threshold_to_consider
        # the angle between heading and goal direction from their dot product (arctan2 does not vectorise)
        cosine = (b.cos_yaw * dx + b.sin_yaw * dy) / np.maximum(distance, np.float32(1e-6))
        return self.config.cost_weight * (fast_arccos(cosine) * far).mean(axis=0)


ARCCOS = np.array([1.5707288, -0.2121144, 0.0742610, -0.0187293], dtype=np.float32)   # Abramowitz & Stegun 4.4.45


def fast_arccos(x: np.ndarray) -> np.ndarray:
    """arccos within 7e-5 rad (float32): a cubic times sqrt(1 - |x|), 7× faster than np.arccos, which does not
    vectorise (it was the cycle's largest single operation); np.where does not vectorise either."""
    a = np.abs(x)
    poly = ((ARCCOS[3] * a + ARCCOS[2]) * a + ARCCOS[1]) * a + ARCCOS[0]
    np.subtract(np.float32(1.0), a, out=a)
    np.clip(a, 0.0, 1.0, out=a)   # (np.maximum does not vectorise)
    half_pi = np.float32(np.pi / 2)
    return half_pi - np.copysign(half_pi - np.sqrt(a, out=a) * poly, x)   # π − arccos|x| where x < 0


@dataclass
class SmoothnessConfig(CriticConfig):
    cost_weight: float = field(default=0.2, metadata=param(
        'Cost per (m/s)² and (rad/s)² of change between steps', min=0.0, max=1e4))


class SmoothnessCritic:
    """Control smoothness: squared change of v and w between steps, starting from the current velocity."""

    def __init__(self, config: SmoothnessConfig) -> None:
        self.config = config

    def score(self, data: CriticData) -> np.ndarray:
        total = np.zeros(data.batch.vx.shape[1], dtype=np.float32)
        for u, now in ((data.batch.vx, data.state.v), (data.batch.wz, data.state.w)):
            change = np.diff(u, axis=0, prepend=np.full((1, u.shape[1]), now, dtype=u.dtype))   # (K, N)
            total += np.einsum('kn,kn->n', change, change)
        return self.config.cost_weight * total


@dataclass
class PreferForwardConfig(CriticConfig):
    cost_weight: float = field(default=5.0, metadata=param('Cost per metre driven backwards', min=0.0, max=1e4))


class PreferForwardCritic:
    """Prefer forward: metres driven backwards cost (the camera looks forward; reversing is blind)."""

    def __init__(self, config: PreferForwardConfig) -> None:
        self.config = config

    def score(self, data: CriticData) -> np.ndarray:
        backwards = np.maximum(-data.batch.vx, 0.0)                      # (K, N)
        return self.config.cost_weight * backwards.sum(axis=0) * data.model_dt

