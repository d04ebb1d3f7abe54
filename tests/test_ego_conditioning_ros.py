"""An ego-motion-aware model in the closed loop over real Fast DDS, three processes: prom_sim (ego camera, /clock,
noisy odom, camera_info, takes /cmd_vel) → prom_predictor (sim time, an ego-warp model made here: conditioned on the
robot's motion and the last frame warped along its plan) → mpc_planner (sim time, prom_sim's camera mounting and
odometry, its goal on goal_pose), whose mpc/velocity_plan goes back to the predictor and /cmd_vel to the simulator.

What a user cares about: the predictions say which motion they were made for, the odometry and plan the predictor
heard once they flow, the planner takes them as seen from the planned poses, and the robot drives to its goal."""
from __future__ import annotations

import json
import math

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, Twist
from prom_common.stamps import ns_of
from prom_predictor.model_card import load_card
from prom_testing.fixture_model import write_ego_fixture_model
from prom_testing.harness import NodeProcess, last_status
from std_msgs.msg import String

from prom_msgs.msg import Prediction, VelocityPlan

# As the sim → predictor → planner test (test_closed_loop_ros): small frames, no crosser, a goal 1.2 m ahead; the
# camera mounting is the default of both nodes, prom_sim's (0.3 m high, 8° down), so neither is told it.
SIM = {'width': 64, 'height': 48, 'step_rate': 10.0, 'real_time_factor': 1.0, 'crossers': 0, 'seed': 3,
       'goal_distance': 1.2, 'max_steps': 1000}
LIMITS = {'vx_max': 0.3, 'wz_max': 1.5}   # the simulated robot's
N_IN, N_OUT = 4, 10


def test_an_ego_warp_model_is_told_the_odometry_and_plan_and_the_planner_drives_on_its_predictions(probe, tmp_path):
    goals = probe.collect(PoseStamped, '/prom_sim/goal')
    predictions = probe.collect(Prediction, '/prom/prediction', 100)
    plans = probe.collect(VelocityPlan, '/mpc/velocity_plan', 100)
    commands = probe.collect(Twist, '/cmd_vel')
    episodes = probe.collect(String, '/prom_sim/episode')
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics', 100)
    card = load_card(write_ego_fixture_model(tmp_path / 'model', n_in=N_IN, n_out=N_OUT))
    assert card.input_names == ['frames', 'motion', 'base']

    def moving_and_told() -> bool:   # a prediction made from frames taken while the odometry said it drove
        return any(len(p.motion) and np.asarray(p.motion).reshape(-1, 2)[:N_IN, 0].min() > 0.05 for p in predictions)

    with NodeProcess('prom_sim', params=SIM) as sim:
        assert probe.wait_until(lambda: bool(goals), timeout=30), sim.output()
        planner_params = {'use_sim_time': True, 'goal_x': 0.0, 'goal_y': 0.0, 'samples': 500,
                          'latent_shape': str(card.latent_shape), **LIMITS}
        predictor_params = {'use_sim_time': True, 'model': str(card.root / 'card.json'), 'backend': 'onnxruntime',
                            'threads': 1, 'publish_filmstrip': False}
        with NodeProcess('prom_predictor', params=predictor_params) as predictor, \
                NodeProcess('mpc_planner', params=planner_params, remaps={'goal_pose': '/prom_sim/goal'}) as planner:
            logs = lambda: f'{sim.output()}\n{predictor.output()}\n{planner.output()}'  # noqa: E731
            assert probe.wait_until(lambda: any(c.linear.x > 0.05 for c in commands), timeout=60), logs()
            assert probe.wait_until(moving_and_told, timeout=30), logs()
            assert probe.wait_until(lambda: bool(episodes), timeout=60), logs()
            result = json.loads(episodes[0].data)
            assert result['outcome'] == 'goal', f'{result}\n{logs()}'
            status = last_status(diagnostics, 'mpc_planner: planning')
            told = last_status(diagnostics, 'prom_predictor: prediction')
            assert planner.interrupt() == 0, planner.output()
            assert predictor.interrupt() == 0, predictor.output()
            assert 'conditioned on motion, base) on onnxruntime' in predictor.output()
            assert 'rejected prediction' not in planner.output()
        assert sim.interrupt() == 0, sim.output()
    # every prediction says what it was conditioned on: (n_in + n_out) rows of (v, w), finite, within the robot's
    conditioned = [p for p in predictions if p.model_id == card.id]
    assert conditioned and all(len(p.motion) == 2 * (N_IN + N_OUT) for p in conditioned)
    rows = np.stack([np.asarray(p.motion, np.float64).reshape(-1, 2) for p in conditioned])
    assert np.isfinite(rows).all() and np.abs(rows[..., 0]).max() <= 0.3 + 0.05
    # once the planner plans, its plan is in the predictions: stamped by a plan it sent (those sent after this probe
    # heard its first), within motion_timeout of the newest frame, forward as it drove
    planned = [p for p in conditioned if ns_of(p.plan_stamp)]
    sent = {ns_of(p.header.stamp) for p in plans}
    assert planned and all(abs(ns_of(p.plan_stamp) - ns_of(p.header.stamp)) <= 0.5e9 for p in planned)
    assert {ns_of(p.plan_stamp) for p in planned if ns_of(p.plan_stamp) >= min(sent)} <= sent
    assert max(np.asarray(p.motion).reshape(-1, 2)[N_IN:, 0].max() for p in planned) > 0.1
    assert status is not None and int(status['predictions_conditioned_on_motion']) >= 5, status
    assert status['predictions_rejected'] == '0', status
    assert told is not None and told['conditioning'] == 'motion, base' and told['camera_info'] == '64×48', told
    assert int(told['odometry_received']) > 0 and int(told['plan_received']) > 0, told
    assert math.isfinite(float(told['inference_p50_ms'])), told
