"""Scenario families of the closed loop: episode `seed` of a family is one fixed scenario, whoever drives the ego.

A family turns a seed into SimEnv.reset options (goal and crossers: start, goal, delay, waypoints, pauses, gains),
plus how long the ego is held still at the start. The definitions and seeds are frozen once results are published,
so later comparisons are fair: change a family only under a new name.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import PresetError
from .robot import BASE_RADIUS, PIDGains

NOMINAL_SPEED = 0.25   # m/s: the ego speed crossers are timed against (a straight drive to the goal)
GOAL_DISTANCE = 3.5    # m
HALF_FOV = math.radians(50.0)   # prom_sim's ego camera sees ±50°
NOMINAL_DT = 0.05      # s, step of the nominal (straight-line) check of a scenario


@dataclass(frozen=True)
class Scenario:
    options: dict[str, Any] | None   # SimEnv.reset options; None: SimEnv's own random crossing (the `side` family)
    hold_s: float = 0.0              # the ego is held still this long at the start (it watches)


@dataclass(frozen=True)
class Family:
    name: str
    crossers: int
    description: str
    make: Callable[[int], Scenario]


def _rng(family: str, seed: int) -> np.random.Generator:
    return np.random.default_rng([seed, sum(ord(c) * 31 ** i for i, c in enumerate(family)) % 2 ** 31])


def in_view(xy: np.ndarray, half_fov: float = HALF_FOV) -> bool:
    """Whether any part of a robot (a BASE_RADIUS circle) centred at xy in the ego frame is within ±half_fov of
    straight ahead."""
    distance = float(np.hypot(*xy))
    if distance <= BASE_RADIUS:
        return True
    return abs(math.atan2(xy[1], xy[0])) - math.asin(BASE_RADIUS / distance) <= half_fov


def _nominal(start: np.ndarray, path: list[np.ndarray], speed: float, delay: float, pauses: list[tuple[float, float]],
             times: np.ndarray) -> np.ndarray:
    """(T, 2) crosser positions at `times` moving along start → path at `speed`, after `delay`, standing during
    `pauses`."""
    legs = [start, *path]
    lengths = np.array([np.hypot(*(b - a)) for a, b in zip(legs[:-1], legs[1:], strict=True)])
    out = np.zeros((len(times), 2))
    for i, t in enumerate(times):
        moving = max(0.0, t - delay) - sum(max(0.0, min(t, b) - max(a, delay)) for a, b in pauses if b > delay)
        s = speed * max(0.0, moving)
        for j, length in enumerate(lengths):
            if s <= length or j == len(lengths) - 1:
                f = min(1.0, s / length) if length > 0 else 1.0
                out[i] = legs[j] + f * (legs[j + 1] - legs[j])
                break
            s -= length
    return out


def _conflict(crosser: np.ndarray, ego: np.ndarray) -> int | None:
    """Index of the nominal closest approach if the two would touch (centres within 2 radii + 5 cm), else None."""
    gaps = np.hypot(*(crosser - ego).T)
    i = int(np.argmin(gaps))
    return i if gaps[i] <= 2 * BASE_RADIUS + 0.05 else None


def _crossing(rng: np.random.Generator, hold_s: float, maneuver: str | None, in_view_s: float | None,
              moving_during_hold_s: float = 0.0) -> tuple[dict[str, Any], tuple[float, float]]:
    """One crosser whose nominal path meets the ego's nominal straight drive (after hold_s) ahead of it; resampled
    until the conditions hold: in view for in_view_s before the conflict, moving for moving_during_hold_s of the
    hold."""
    for _ in range(1000):
        goal = (GOAL_DISTANCE, float(rng.uniform(-0.3, 0.3)))
        side = 1.0 if rng.random() < 0.5 else -1.0
        x_cross = float(rng.uniform(1.5, 3.0))
        start = np.array([x_cross + rng.uniform(-0.3, 1.2), side * rng.uniform(0.8, 2.2)])
        end = np.array([x_cross + rng.uniform(-0.6, 0.3), -side * rng.uniform(0.9, 1.6)])
        gains = PIDGains.sample(rng)
        path: list[np.ndarray] = [end]
        pauses: list[tuple[float, float]] = []
        crossing_point = np.array([x_cross, goal[1] * x_cross / GOAL_DISTANCE])
        to_path = float(np.hypot(*(crossing_point - start)))
        # set off so as to reach the ego's path about when the ego would
        delay = hold_s + x_cross / NOMINAL_SPEED - to_path / gains.v_max + float(rng.uniform(-1.0, 1.0))
        if maneuver == 'turn':   # cross to the path, then turn along it: toward the ego, or away
            ahead = crossing_point + np.array([float(rng.choice([-1.2, 1.2])), 0.0])
            path = [crossing_point, ahead]
        elif maneuver == 'stop':   # stop short of the path for a while (setting off earlier), then go on across
            pause = float(rng.uniform(1.5, 3.0))
            delay -= pause
            pause_from = delay + max(0.0, to_path - float(rng.uniform(0.3, 0.6))) / gains.v_max
            pauses = [(pause_from, pause_from + pause)]
        if delay < 0.0 or (moving_during_hold_s > 0 and delay > hold_s - moving_during_hold_s):
            continue
        times = np.arange(0.0, 40.0, NOMINAL_DT)
        crosser = _nominal(start, path, gains.v_max, delay, pauses, times)
        ego_x = np.minimum(NOMINAL_SPEED * np.maximum(times - hold_s, 0.0), GOAL_DISTANCE)
        ego = np.column_stack([ego_x, goal[1] * ego_x / GOAL_DISTANCE])
        i = _conflict(crosser, ego)
        if i is None:
            continue
        if in_view_s is not None:
            first = max(0, i - int(round(in_view_s / NOMINAL_DT)))
            if not all(in_view(crosser[j] - ego[j]) for j in range(first, i + 1)):
                continue
        yaw = math.atan2(*(path[0] - start)[::-1])
        spec: dict[str, Any] = {'start': (float(start[0]), float(start[1]), yaw),
                                'goal': tuple(float(v) for v in path[-1]), 'delay': float(delay),
                                'gains': gains.to_dict()}
        if len(path) > 1:
            spec['waypoints'] = [tuple(float(v) for v in p) for p in path[:-1]]
        if pauses:
            spec['pauses'] = pauses
        return spec, goal
    raise RuntimeError('no scenario met the family conditions in 1000 draws')   # a bug in a family definition


def _ahead(seed: int) -> Scenario:
    spec, goal = _crossing(_rng('ahead', seed), 0.0, None, in_view_s=1.0)
    return Scenario({'goal': goal, 'crossers': {'crosser0': spec}})


def _still_start(seed: int) -> Scenario:
    spec, goal = _crossing(_rng('still_start', seed), 2.0, None, in_view_s=1.0, moving_during_hold_s=1.0)
    return Scenario({'goal': goal, 'crossers': {'crosser0': spec}}, hold_s=2.0)


def _maneuver(seed: int) -> Scenario:
    rng = _rng('maneuver', seed)
    spec, goal = _crossing(rng, 0.0, str(rng.choice(['turn', 'stop'])), in_view_s=None)
    return Scenario({'goal': goal, 'crossers': {'crosser0': spec}})


def _simenv_random(seed: int) -> Scenario:
    return Scenario(None)


FAMILIES: dict[str, Family] = {f.name: f for f in (
    Family('ahead', 1, 'one crosser passing ahead, in the camera view for ≥ 1 s before the conflict', _ahead),
    Family('side', 1, "SimEnv's own timed crossings, many from the side (the earlier benchmark's episodes)",
           _simenv_random),
    Family('two', 2, "two crossers, SimEnv's own timed crossings", _simenv_random),
    Family('still_start', 1, 'the ego is held 2 s watching a crosser already moving, then goes', _still_start),
    Family('maneuver', 1, 'a crosser that stops short of the path or turns along it (constant velocity is wrong)',
           _maneuver),
)}


def family(name: str) -> Family:
    try:
        return FAMILIES[name]
    except KeyError:
        raise PresetError(f"unknown family '{name}': choose from {', '.join(FAMILIES)}") from None
