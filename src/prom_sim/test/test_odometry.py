"""Wheel odometry: exact without noise, repeatable from its seed, drifting with it as wheel odometry does."""
from __future__ import annotations

import numpy as np
import pytest
from prom_sim.env import SimEnv, SimEnvConfig
from prom_sim.odometry import OdometryNoise, WheelOdometry

EXACT = OdometryNoise(0.0, 0.0, 0.0, 0.0)


def drive(noise: OdometryNoise, seed: int, seconds: float = 10.0) -> np.ndarray:
    odometry = WheelOdometry(noise)
    odometry.reset(np.random.default_rng(seed))
    for _ in range(int(seconds / 0.02)):
        odometry.step(0.3, 0.2, 0.02)
    return odometry.pose


def test_without_noise_it_integrates_the_arc_exactly():
    r, angle = 0.3 / 0.2, 0.2 * 10.0
    assert drive(EXACT, 0) == pytest.approx([r * np.sin(angle), r * (1 - np.cos(angle)), angle], abs=1e-9)


def test_noise_is_repeatable_from_the_seed_and_drifts_a_few_percent():
    assert np.array_equal(drive(OdometryNoise(), 3), drive(OdometryNoise(), 3))
    truth = drive(EXACT, 0)
    errors = [np.hypot(*(drive(OdometryNoise(), seed)[:2] - truth[:2])) for seed in range(20)]
    assert 0.0 < np.median(errors) < 0.05 * 3.0, 'a few percent of the 3 m driven'
    with pytest.raises(ValueError):
        OdometryNoise(linear_std=-1.0)


def test_the_environment_reports_odometry_that_follows_the_robot():
    env = SimEnv(SimEnvConfig(width=32, height=24, crossers=0, odometry=EXACT))
    try:
        _, info = env.reset(seed=0)
        for _ in range(30):
            _, _, _, _, info = env.step(np.array([0.25, 0.3]))
        assert info['odometry'][:2] == pytest.approx(info['ego_pose'][:2], abs=0.02)
        assert info['odometry'][3:] == pytest.approx(info['ego_velocity'], abs=0.02)
    finally:
        env.close()
