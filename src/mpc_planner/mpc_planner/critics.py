"""Cost terms of the MPPI optimiser, each a small class with its weight, scoring the whole batch at once.

As in nav2_mppi_controller, critics are chosen by name from a registry (`critics` parameter) and their costs add.
Every `score` is vectorised over the N samples: (K, N) arrays in (time-major), (N,) costs out, no loop over samples.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import Protocol

import numpy as np

from mpc_planner.config import PlannerConfig
from mpc_planner.data import ObstacleCostMap, ObstacleForecast, RobotState, Trajectories
from mpc_planner.errors import UnknownComponentError


@dataclass
class CriticInput:
    """What the critics see in one cycle."""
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
        return dx, dy, np.hypot(dx, dy)


class Critic(Protocol):
    name: str

    def score(self, data: CriticInput) -> np.ndarray:
        """(N,) weighted cost of each sample."""


class GoalCritic:
    """Goal progress: mean distance to the goal over the rollout (getting closer sooner costs less)."""
    name = 'goal'

    def __init__(self, config: PlannerConfig) -> None:
        self.weight = config.goal_weight

    def score(self, data: CriticInput) -> np.ndarray:
        return self.weight * data.to_goal[2].mean(axis=0)


class ObstaclesCritic:
    """Inflated obstacle cost at the matching future time, summed over the rollout; a rollout that enters an
    obstacle (inside the robot radius) also pays `collision_cost`. Within `near_goal_distance` of the goal only
    collisions count (as in Nav2), so a goal beside an obstacle can still be reached."""
    name = 'obstacles'

    def __init__(self, config: PlannerConfig) -> None:
        self.weight = config.obstacle_weight
        self.collision_cost = config.collision_cost
        self.near_goal_distance = config.obstacle_near_goal_distance

    def score(self, data: CriticInput) -> np.ndarray:
        if data.cost_map is None:
            return np.zeros(data.batch.x.shape[1])
        cost = data.cost_map.lookup(data.forecast_x, data.forecast_y, data.forecast_steps)   # (K, N)
        collides = (cost >= 1.0).any(axis=0)
        if self.near_goal_distance > 0:
            cost = np.where((data.to_goal[2] > self.near_goal_distance) | (cost >= 1.0), cost, np.float32(0.0))
        return self.weight * cost.sum(axis=0) + self.collision_cost * collides


class AreaGrowthCritic:
    """The paper's reward, made to depend on the action: where the obstacles' area grows in the predicted frames,
    driving toward them (forward speed along their bearing) costs in proportion to the growth, so slowing down or
    turning away from a looming obstacle is what scores well."""
    name = 'area_growth'

    def __init__(self, config: PlannerConfig) -> None:
        self.weight = config.area_growth_weight

    def score(self, data: CriticInput) -> np.ndarray:
        if data.forecast is None or not data.forecast.area_growth.any():
            return np.zeros(data.batch.x.shape[1])
        steps = np.minimum(data.forecast_steps, data.forecast.horizon - 1)         # past the forecast: its last
        growth = data.forecast.area_growth[steps].astype(np.float32)[:, None]      # (K, 1)
        bearing = data.forecast.bearing[steps].astype(np.float32)[:, None]         # (K, 1)
        toward = np.maximum(np.cos(data.forecast_yaw - bearing), 0.0)              # (K, N)
        forward = np.maximum(data.batch.vx, 0.0)                                    # (K, N)
        return self.weight * (growth * toward * forward).sum(axis=0) * data.model_dt


class PathAlignCritic:
    """Stay near the straight path from where the goal was given to the goal: mean lateral distance from it. A
    detour costs, so yielding to a crosser (slowing, waiting) beats racing it sideways."""
    name = 'path_align'

    def __init__(self, config: PlannerConfig) -> None:
        self.weight = config.path_align_weight

    def score(self, data: CriticInput) -> np.ndarray:
        direction = data.goal - data.path_start
        length = float(np.hypot(*direction))
        if length < 1e-6:
            return np.zeros(data.batch.x.shape[1], dtype=np.float32)
        ux, uy = direction / length
        lateral = np.abs((data.batch.x - data.path_start[0]) * uy - (data.batch.y - data.path_start[1]) * ux)
        return self.weight * lateral.mean(axis=0)


class GoalAngleCritic:
    """Face the goal: mean absolute angle between each rollout pose's heading and the direction to the goal, while
    farther than `goal_angle_distance` from it. Without it, a robot turned away by an avoidance reverses slowly
    toward the goal (every other cost is content with that) instead of turning round."""
    name = 'goal_angle'

    def __init__(self, config: PlannerConfig) -> None:
        self.weight = config.goal_angle_weight
        self.distance = config.goal_angle_distance

    def score(self, data: CriticInput) -> np.ndarray:
        b = data.batch
        dx, dy, distance = data.to_goal                                                   # (K, N) each
        far = distance > self.distance
        # the angle between heading and goal direction from their dot product: cos, sin and arccos vectorise
        # (SIMD), arctan2 and a complex exp do not, and were 4 of the cycle's 9 ms
        cosine = (np.cos(b.yaw) * dx + np.sin(b.yaw) * dy) / np.maximum(distance, np.float32(1e-6))
        error = np.arccos(np.clip(cosine, -1.0, 1.0))                                     # (K, N) in [0, π]
        return self.weight * (error * far).mean(axis=0)


class SmoothnessCritic:
    """Control smoothness: squared change of v and w between steps, starting from the current velocity."""
    name = 'smoothness'

    def __init__(self, config: PlannerConfig) -> None:
        self.weight = config.smoothness_weight

    def score(self, data: CriticInput) -> np.ndarray:
        total = np.zeros(data.batch.vx.shape[1], dtype=np.float32)
        for u, now in ((data.batch.vx, data.state.v), (data.batch.wz, data.state.w)):
            change = np.diff(u, axis=0, prepend=np.full((1, u.shape[1]), now, dtype=u.dtype))   # (K, N)
            total += np.einsum('kn,kn->n', change, change)
        return self.weight * total


class PreferForwardCritic:
    """Prefer forward: metres driven backwards cost (the camera looks forward; reversing is blind)."""
    name = 'prefer_forward'

    def __init__(self, config: PlannerConfig) -> None:
        self.weight = config.prefer_forward_weight

    def score(self, data: CriticInput) -> np.ndarray:
        backwards = np.maximum(-data.batch.vx, 0.0)                      # (K, N)
        return self.weight * backwards.sum(axis=0) * data.model_dt


CRITICS: dict[str, Callable[[PlannerConfig], Critic]] = {
    'goal': GoalCritic,
    'obstacles': ObstaclesCritic,
    'area_growth': AreaGrowthCritic,
    'path_align': PathAlignCritic,
    'goal_angle': GoalAngleCritic,
    'smoothness': SmoothnessCritic,
    'prefer_forward': PreferForwardCritic,
}


def make_critics(names: list[str], config: PlannerConfig) -> list[Critic]:
    unknown = [n for n in names if n not in CRITICS]
    if unknown:
        raise UnknownComponentError(f"critic(s) {', '.join(unknown)} not registered; choose from {', '.join(CRITICS)}")
    return [CRITICS[n](config) for n in names]
