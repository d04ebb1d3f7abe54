"""The closed-loop benchmark's episodes mean what they say: on a fixed scenario the straight policy is hit by a robot
crossing its path and the ground-truth MPC is not, with the path clear the straight policy reaches its goal, rates
come with their intervals, and a run resumes from its log. (ROS-free; a small camera keeps it to seconds.)"""
from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
from mpc_planner.data import ObstacleForecast
from prom_bench.episodes import (
    HIT_STEPS,
    BenchConfig,
    Episode,
    forecast_precision,
    logged,
    models_of,
    read_log,
    run,
    run_episode,
    summarise,
    wilson,
)
from prom_bench.policies import make_policy
from prom_common.errors import ConfigError
from prom_predictor.inference import load_backend
from prom_predictor.model_card import ModelCard, load_card
from prom_sim.env import SimEnv, SimEnvConfig
from prom_testing.fixture_model import write_ego_fixture_model

GOAL = (1.5, 0.0)
# A robot starting 0.9 m left of the ego's path at x = 1 m and driving straight across it: the ego, driving at
# 0.25 m/s, gets there at the same time.
CROSSING = {'goal': GOAL, 'crossers': {'crosser0': {'start': (1.0, 0.9, -math.pi / 2), 'goal': (1.0, -1.5)}}}
# The same robot well off to the side, going nowhere near the path.
CLEAR = {'goal': GOAL, 'crossers': {'crosser0': {'start': (1.0, 2.0, 0.0), 'goal': (1.3, 2.0)}}}


@pytest.fixture(scope='module')
def env():
    e = SimEnv(SimEnvConfig(width=64, height=48, max_steps=200))
    yield e
    e.close()


@pytest.fixture(scope='module')
def card(tmp_path_factory):
    # what the policies read of a model card: the window and horizon, frame size and period (no network runs here)
    root = tmp_path_factory.mktemp('card')
    return ModelCard(id='test-000000000000', name='test', arch={}, n_in=10, n_out=10, height=64, width=64,
                     channels=1, frame_period=0.1, latent_shape=[32, 8, 8], weights='', onnx='', root=root)


def test_straight_reaches_the_goal_when_nothing_is_in_its_way(env, card):
    episode = run_episode(env, make_policy('straight', card, None, env.config), 0, CLEAR)
    assert episode.outcome == 'goal' and episode.success
    assert episode.min_clearance_m > 1.0
    assert episode.path_length_m == pytest.approx(GOAL[0] - env.config.goal_tolerance, abs=0.1)


def test_a_crossing_hits_straight_but_not_the_mpc_with_the_true_future(env, card):
    straight = run_episode(env, make_policy('straight', card, None, env.config), 0, CROSSING)
    assert straight.outcome == 'collision' and straight.min_clearance_m <= 0.0
    oracle = run_episode(env, make_policy('mpc_oracle', card, None, env.config), 0, CROSSING)
    assert oracle.outcome == 'goal' and oracle.min_clearance_m > 0.1
    assert oracle.forecast_chances and oracle.forecast_hits[0] == oracle.forecast_chances[0], \
        'the true future puts an obstacle where the crosser is'
    assert oracle.forecast_points[0] > 0 and oracle.forecast_points_near == oracle.forecast_points, \
        'every point of the true future is on a crosser: no phantom'
    assert summarise([oracle])['forecast_precision']['h1'] == 1.0


def test_precision_counts_points_away_from_every_crosser_as_phantoms():
    # the ego at (1, 0) facing +y; one crosser at world (1, 2), still; a forecast with a point on it (2 m ahead of
    # the ego), one 1 m to the ego's right (world (2, 0): a phantom) and one 5 m ahead (outside HIT_RANGE)
    ego, crosser = np.array([1.0, 0.0, math.pi / 2]), np.array([[1.0, 2.0, 0.0]])
    layer = np.array([[2.0, 0.0], [0.0, -1.0], [5.0, 0.0]])
    forecast = ObstacleForecast(1.0, 0.1, [layer] * max(HIT_STEPS), np.zeros(10), np.zeros(10))
    truth = {i: (ego, crosser) for i in range(0, 40)}
    points, near = forecast_precision([(1.0, ego, forecast)], truth, 0.1)
    assert points == [2] * len(HIT_STEPS) and near == [1] * len(HIT_STEPS)


def test_a_held_ego_does_not_move_for_the_hold(env, card):
    episode = run_episode(env, make_policy('straight', card, None, env.config), 0, CLEAR, hold_s=2.0)
    free = run_episode(env, make_policy('straight', card, None, env.config), 0, CLEAR)
    assert episode.outcome == 'goal'
    assert episode.time_s == pytest.approx(free.time_s + 2.0, abs=0.25)


def test_an_ego_model_is_told_the_odometry_camera_and_plan_as_the_node_tells_it(env, card, tmp_path):
    # an ego-warp model (untrained: about the last frame warped along the plan) through the node's core: what it was
    # conditioned on reached it from the simulator's odometry and camera and from the planner's own plan
    ego = load_card(write_ego_fixture_model(tmp_path / 'ego', n_in=card.n_in, n_out=card.n_out))
    policy = make_policy('mpc_prom_net_ego', card, None, env.config, ego=(ego, load_backend('onnxruntime', ego, 1)))
    episode = run_episode(env, policy, 0, CLEAR)
    assert episode.outcome == 'goal', episode
    online = policy.online
    assert online is not None and online.predictions > 0
    told = online.conditioning
    assert told.received['camera_info'] == 1 and told.received['odometry'] > 0 and told.received['plan'] > 0
    assert told.without['plan'] <= 1, 'after the first plan, every prediction was made along the planned motion'
    assert told.without['odometry'] == 0 and told.waiting == 0
    assert online.evaluator.scored > 0, 'scored as the node scores them: what the copy-last fallback decides on'
    # and the planner read its frames as the node's Prediction.motion tells it: seen from the planned poses
    assert policy.planner.conditioned == online.predictions


def test_summary_rates_count_outcomes_with_wilson_intervals():
    rows = [Episode('p', s, outcome, 10.0 + s, 0.1 * s, 0.0, 3.0, 0.0, 1.0)
            for s, outcome in enumerate(['goal', 'collision', 'goal', 'timeout'])]
    summary = summarise(rows)
    assert (summary['success_rate'], summary['collision_rate'], summary['timeout_rate']) == (0.5, 0.25, 0.25)
    assert summary['mean_time_to_goal_s'] == pytest.approx(11.0)   # over the successful episodes only
    low, high = summary['success_95']
    assert low < 0.5 < high


def test_a_collision_with_the_crossers_centre_beyond_the_cameras_view_counts_as_out_of_view():
    bearings = {'collision': [30.0, -70.0, 50.5], 'goal': [80.0]}
    rows = [Episode('p', i, outcome, 10.0, 0.0, bearing, 3.0, 0.0, 1.0)
            for i, (outcome, bearing) in enumerate((o, b) for o, bs in bearings.items() for b in bs)]
    assert summarise(rows)['collisions_out_of_view'] == 2   # -70° and 50.5°, beyond ±50°; not the goal's


def test_wilson_interval_matches_the_textbook_values():
    assert wilson(97, 100) == pytest.approx((0.9154, 0.9897), abs=1e-3)
    assert wilson(0, 20) == pytest.approx((0.0, 0.1611), abs=1e-3)
    low, high = wilson(100, 100)
    assert high == 1.0 and low == pytest.approx(0.963, abs=1e-3)


def test_a_run_resumes_from_its_log_and_a_torn_line_is_skipped(card, tmp_path):
    config = BenchConfig(family='ahead', episodes=2, width=64, height=48, max_steps=5)
    log = tmp_path / 'log.jsonl'
    first = run(config, card, ['straight'], log=log)
    assert [e.seed for e in first['straight']] == [0, 1]
    with log.open('a') as f:
        f.write('{"policy": "straight", "se')   # a run killed mid-write
    ran: list[Episode] = []
    again = run(config, card, ['straight'], log=log, progress=ran.append)
    assert ran == [] and again == first
    more = run(BenchConfig(family='ahead', episodes=3, width=64, height=48, max_steps=5), card, ['straight'], log=log,
               progress=ran.append)
    assert [e.seed for e in ran] == [2] and len(more['straight']) == 3
    assert [json.loads(line)['seed'] for line in log.read_text().splitlines()[:2]] == [0, 1]
    assert len(list(read_log(log))) == 3


def test_a_log_keeps_each_models_episodes_apart(card, tmp_path):
    # a log that ran mpc_prom_net on another model first: those episodes are not this model's to resume or report
    config = BenchConfig(family='ahead', episodes=2)
    log = tmp_path / 'log.jsonl'
    rows = [Episode('mpc_prom_net', 0, 'goal', 15.0, 0.3, 0.0, 3.5, 0.1, 1.0, family='ahead', model_id='old-1'),
            Episode('mpc_prom_net', 1, 'goal', 15.0, 0.3, 0.0, 3.5, 0.1, 1.0, family='ahead', model_id=card.id),
            Episode('straight', 0, 'collision', 9.0, 0.0, 0.0, 2.0, 1.5, 1.0, family='ahead')]
    log.write_text(''.join(json.dumps(dataclasses.asdict(e)) + '\n' for e in rows))
    models = models_of(['mpc_prom_net', 'straight'], card, None)
    assert models == {'mpc_prom_net': card.id, 'straight': ''}
    assert sorted(logged(log, config, models)) == [('mpc_prom_net', 1), ('straight', 0)]
    assert sorted(logged(log, config, {'mpc_prom_net': 'old-1'})) == [('mpc_prom_net', 0)]


def test_an_ablation_reaches_every_mpc_policys_planner_and_is_logged_apart(card, tmp_path):
    from mpc_planner.config import PlannerConfig

    # named against the planner's defaults when the logs were begun, not today's
    assert BenchConfig(family='ahead').log_name == 'sim_lab-ahead-tracked-patience-3.jsonl'
    assert BenchConfig(family='ahead', extrapolation='constant_velocity', detour_patience=0.0).log_name \
        == 'sim_lab-ahead.jsonl'
    ablation = BenchConfig(family='ahead', extrapolation='tracked', compensation=True, fallback=False,
                           min_obstacle_height=0.1)
    assert ablation.log_name == 'sim_lab-ahead-no-fallback-tracked-compensated-min-height-0.1-patience-3.jsonl'
    assert ablation.is_ablation and BenchConfig(without_critics=('area_growth',)).is_ablation
    assert not BenchConfig(family='two', episodes=20).is_ablation   # the planner's defaults: the default results
    with pytest.raises(ConfigError, match='give this ablation its own --out'):
        ablation.check_out(tmp_path / 'closed_loop.json', tmp_path / 'closed_loop.json')
    ablation.check_out(tmp_path / 'closed_loop_foreground.json', tmp_path / 'closed_loop.json')
    BenchConfig().check_out(tmp_path / 'closed_loop.json', tmp_path / 'closed_loop.json')
    env_config = SimEnvConfig(width=64, height=48)
    for name in ('mpc_constant_velocity', 'mpc_reactive', 'mpc_oracle'):
        policy = make_policy(name, card, None, env_config, planner=ablation.planner)
        assert policy.settings.background_compensation   # type: ignore[attr-defined]
        assert policy.settings.min_obstacle_height == 0.1   # type: ignore[attr-defined]
        held = name == 'mpc_reactive'   # reactive is held still whatever the extrapolation
        assert policy.settings.obstacle_extrapolation == ('hold' if held else 'tracked')  # type: ignore[attr-defined]
    default = make_policy('mpc_constant_velocity', card, None, env_config)
    assert default.settings.background_compensation == PlannerConfig.background_compensation  # type: ignore[attr-defined]
