"""The closed-loop benchmark's episodes mean what they say: on a fixed scenario the straight policy is hit by a robot
crossing its path and the ground-truth MPC is not, and with the path clear the straight policy reaches its goal.
(ROS-free; a small camera keeps it to a few seconds.)"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from prom_predictor.model_card import ModelCard
from prom_sim.env import SimEnv, SimEnvConfig

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'scripts' / 'bench'))
import closed_loop  # noqa: E402

GOAL = (1.5, 0.0)
# A robot starting 0.9 m left of the ego's path at x = 1 m and driving straight across it: the ego, driving at
# 0.25 m/s, gets there at the same time.
CROSSING = {'goal': GOAL, 'crossers': {'crosser0': {'start': (1.0, 0.9, -math.pi / 2), 'goal': (1.0, -1.5)}}}
# The same robot well off to the side, going nowhere near the path.
CLEAR = {'goal': GOAL, 'crossers': {'crosser0': {'start': (1.0, 2.0, 0.0), 'goal': (1.3, 2.0)}}}


@pytest.fixture(scope='module')
def env():
    e = SimEnv(SimEnvConfig(width=64, height=48, max_steps=60))
    yield e
    e.close()


@pytest.fixture(scope='module')
def card():
    # what the policies read of a model card: the window and horizon, frame size and period (no network runs here)
    return ModelCard(id='test-000000000000', name='test', arch={}, n_in=10, n_out=10, height=64, width=64,
                     channels=1, frame_period=0.1, latent_shape=[32, 8, 8], weights='', onnx='')


def test_straight_reaches_the_goal_when_nothing_is_in_its_way(env, card):
    episode = closed_loop.run_episode(env, closed_loop.make_policy('straight', card, None, env.config), 0, CLEAR)
    assert episode.outcome == 'goal' and episode.success
    assert episode.min_clearance_m > 1.0
    assert episode.path_length_m == pytest.approx(GOAL[0] - env.config.goal_tolerance, abs=0.1)


def test_a_crossing_hits_straight_but_not_the_mpc_with_the_true_future(env, card):
    straight = closed_loop.run_episode(env, closed_loop.make_policy('straight', card, None, env.config), 0, CROSSING)
    assert straight.outcome == 'collision' and straight.min_clearance_m <= 0.0
    oracle = closed_loop.run_episode(env, closed_loop.make_policy('mpc_oracle', card, None, env.config), 0, CROSSING)
    assert oracle.outcome != 'collision' and oracle.min_clearance_m > 0.1
    assert oracle.path_length_m > 0.5, 'it kept clear by moving, not by never starting'


def test_summary_rates_count_outcomes():
    rows = [closed_loop.Episode('p', s, outcome, 10.0 + s, 0.1 * s, 0.0, 3.0, 0.0, 1.0)
            for s, outcome in enumerate(['goal', 'collision', 'goal', 'timeout'])]
    summary = closed_loop.summarise(rows)
    assert (summary['success_rate'], summary['collision_rate'], summary['timeout_rate']) == (0.5, 0.25, 0.25)
    assert summary['mean_time_to_goal_s'] == pytest.approx(11.0)   # over the successful episodes only


def test_in_view_means_some_part_of_the_robot_is_within_the_cameras_field_of_view():
    half_fov = math.radians(50.0)
    assert closed_loop.in_view((1.0, 0.0), half_fov)
    assert closed_loop.in_view((0.3, -0.6), half_fov)        # centre at -63°, its near edge at -49°
    assert not closed_loop.in_view((0.0, -1.0), half_fov)    # beside the robot
    assert not closed_loop.in_view((-1.0, 0.0), half_fov)    # behind it


def test_step_background_ignores_a_brightness_drift_along_the_horizon_that_prom_net_takes_for_obstacles():
    from mpc_planner.config import PlannerConfig
    from mpc_planner.obstacles import PromNetPredictor
    from mpc_planner.synthetic import Box, camera_64, prediction

    camera = camera_64(pitch=math.radians(8.0))
    config = PlannerConfig(camera_pitch=math.radians(8.0))
    plain, per_step = PromNetPredictor(config), closed_loop.StepBackgroundPredictor(config)
    for i in range(6):   # a box standing 1.5 m ahead; every predicted frame k is 4·k grey levels brighter
        p = prediction(camera, [[Box(1.5, 0.0)]] * 10, stamp=0.1 * i)
        p.frames = np.clip(p.frames.astype(int) + 4 * np.arange(10)[:, None, None], 0, 255).astype(np.uint8)
        drifting, steady = plain.forecast(p, camera), per_step.forecast(p, camera)
    assert drifting is not None and steady is not None
    assert len(drifting.points[0]) == 0 and len(drifting.points[-1]) > 20, 'the drift lights up the whole floor'
    assert len(steady.points[-1]) == len(steady.points[0]) == 0, 'a box that never moves is background'
