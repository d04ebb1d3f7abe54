"""Scenario families: a seed is one fixed scenario, each family's scenarios have the property it is named for, and
the simulator plays them (a straight drive to the goal meets the crosser)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from prom_sim.env import SimEnv, SimEnvConfig
from prom_sim.errors import PresetError
from prom_sim.scenarios import FAMILIES, family


@pytest.mark.parametrize('name', sorted(FAMILIES))
def test_a_seed_is_one_fixed_scenario(name):
    assert family(name).make(7) == family(name).make(7)
    if name not in ('side', 'two'):
        assert family(name).make(7) != family(name).make(8)


def test_family_properties():
    for seed in range(20):
        ahead = family('ahead').make(seed)
        assert ahead.hold_s == 0.0 and set(ahead.options['crossers']) == {'crosser0'}
        still = family('still_start').make(seed)
        assert still.hold_s == 2.0 and still.options['crossers']['crosser0']['delay'] <= 1.0, \
            'the crosser moves while the ego watches'
        spec = family('maneuver').make(seed).options['crossers']['crosser0']
        assert 'waypoints' in spec or 'pauses' in spec
    assert family('two').crossers == 2
    with pytest.raises(PresetError, match='choose from'):
        family('nope')


def straight_to_goal(env: SimEnv, options: dict, hold_s: float = 0.0) -> tuple[bool, float]:
    """(collided, min clearance) driving at 0.25 m/s steering to the goal."""
    _, info = env.reset(seed=0, options=options)
    clearance = math.inf
    for _ in range(300):
        x, y, yaw = info['ego_pose']
        gx, gy = info['goal']
        error = math.atan2(gy - y, gx - x) - yaw
        w = float(np.clip(2.0 * math.atan2(math.sin(error), math.cos(error)), -1.5, 1.5))
        _, _, terminated, truncated, info = env.step(np.array([0.25, w] if info['time'] >= hold_s else [0.0, 0.0]))
        clearance = min(clearance, info['min_clearance'])
        if terminated or truncated:
            return bool(info['collision']), clearance
    return False, clearance


def test_straight_driving_meets_the_crosser_in_most_ahead_and_maneuver_episodes():
    env = SimEnv(SimEnvConfig(width=32, height=24, max_steps=300))
    try:
        for name in ('ahead', 'still_start', 'maneuver'):
            hits = 0
            for seed in range(4):
                scenario = family(name).make(seed)
                collided, clearance = straight_to_goal(env, scenario.options, scenario.hold_s)
                hits += collided or clearance < 0.1
            assert hits >= 3, f'{name}: a crosser that never comes near the path tests nothing'
    finally:
        env.close()
