"""The closed-loop environment: Gymnasium-style API, deterministic, contact collisions, an exact oracle."""
from __future__ import annotations

import math

import numpy as np
import pytest
from prom_sim.env import SimEnv, SimEnvConfig


@pytest.fixture(scope='module')
def env():
    e = SimEnv(SimEnvConfig(width=64, height=48, crossers=2))
    yield e
    e.close()


def _rollout(env: SimEnv, seed: int, n: int = 15):
    obs, info = env.reset(seed=seed)
    frames, infos = [obs], [info]
    actions = np.random.default_rng(123).uniform(env.action_space.low, env.action_space.high, (n, 2))
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        frames.append(obs)
        infos.append({**info, 'reward': reward})
        if terminated or truncated:
            break
    return np.stack(frames), infos


def _same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


def test_two_rollouts_with_the_same_seed_are_exactly_equal(env):
    frames_a, infos_a = _rollout(env, seed=7)
    frames_b, infos_b = _rollout(env, seed=7)
    assert np.array_equal(frames_a, frames_b)
    assert all(_same(a, b) for a, b in zip(infos_a, infos_b, strict=True))
    other = SimEnv(SimEnvConfig(width=64, height=48, crossers=2))
    try:
        frames_c, infos_c = _rollout(other, seed=7)  # a fresh environment too
    finally:
        other.close()
    assert np.array_equal(frames_a, frames_c)


def test_another_seed_is_another_scenario(env):
    _, info_a = env.reset(seed=1)
    _, info_b = env.reset(seed=2)
    assert not np.allclose(info_a['crosser_poses'], info_b['crosser_poses'])


def test_spaces_describe_what_step_takes_and_returns(env):
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs) and obs.dtype == np.uint8
    assert env.action_space.shape == (2,)
    obs, reward, terminated, truncated, info = env.step(np.array([10.0, -10.0]))  # clipped to the limits
    assert env.observation_space.contains(obs) and isinstance(reward, float)
    assert info['ego_velocity'][0] <= env.config.v_max + 0.05


def test_driving_straight_reaches_the_goal():
    env = SimEnv(SimEnvConfig(width=32, height=24, crossers=0, goal_distance=1.0))
    try:
        env.reset(seed=0, options={'goal': (1.0, 0.0)})
        for _ in range(100):
            _, reward, terminated, truncated, info = env.step(np.array([0.3, 0.0]))
            if terminated or truncated:
                break
        assert terminated and info['reached_goal'] and not info['collision'] and reward > 5
    finally:
        env.close()


def test_a_crossing_robot_driving_into_the_ego_is_a_collision():
    env = SimEnv(SimEnvConfig(width=32, height=24, crossers=1))
    try:
        env.reset(seed=0, options={'crossers': {'crosser0': {'start': (1.0, 0.0, math.pi), 'goal': (-2.0, 0.0)}}})
        for _ in range(60):
            _, reward, terminated, truncated, info = env.step(np.array([0.0, 0.0]))
            if terminated:
                break
        assert terminated and info['collision'] and reward < -5
        assert info['min_clearance'] < 0.05
    finally:
        env.close()


def test_future_poses_are_the_ground_truth_future(env):
    env.reset(seed=3)
    action = np.array([0.1, 0.2])
    env.step(action)
    before = env._info(collided=False)['crosser_poses']
    future = env.future_poses(steps=6)
    assert np.array_equal(env._info(collided=False)['crosser_poses'], before)  # looking ahead changed nothing
    for k in range(6):
        _, _, terminated, _, info = env.step(action)
        assert np.allclose(info['crosser_poses'], future[:, k], atol=1e-9)
        if terminated:
            break


def test_step_before_reset_is_an_error():
    env = SimEnv(SimEnvConfig(width=32, height=24))
    try:
        with pytest.raises(RuntimeError, match='reset'):
            env.step(np.zeros(2))
    finally:
        env.close()
