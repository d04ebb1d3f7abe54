"""The whole closed loop over real Fast DDS, three processes: prom_sim (ego camera, /clock, noisy odom, takes /cmd_vel)
→ prom_predictor (sim time, a fixture model made here) → mpc_planner (sim time, prom_sim's camera mounting, its
odometry, prom_sim's goal remapped onto goal_pose as a ROS user wires it) → /cmd_vel back to the simulator. What a
user cares about: predictions flow, the planner commands motion, and the simulated robot drives to its goal."""
from __future__ import annotations

import json
import math

from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from prom_predictor.model_card import load_card
from prom_testing.fixture_model import write_fixture_model
from prom_testing.harness import NodeProcess
from std_msgs.msg import String

from prom_msgs.msg import Prediction

# Small frames (the predictor resizes them to the model's 64×64 anyway); no crosser, so the only thing tested is the
# loop itself; a goal 1.2 m ahead is reached in ~6 s of simulated time.
SIM = {'width': 64, 'height': 48, 'step_rate': 10.0, 'real_time_factor': 1.0, 'crossers': 0, 'seed': 3,
       'goal_distance': 1.2, 'max_steps': 1000}
CAMERA = {'camera_height': 0.3, 'camera_pitch': math.radians(8.0), 'camera_x_offset': 0.0}   # prom_sim's camera
LIMITS = {'vx_max': 0.3, 'wz_max': 1.5}   # the simulated robot's (prom_sim clips v to 0.3 m/s)


def test_sim_predictor_and_planner_drive_the_robot_to_its_goal(probe, tmp_path):
    goals = probe.collect(PoseStamped, '/prom_sim/goal')
    truth = probe.collect(Odometry, '/prom_sim/ground_truth')
    predictions = probe.collect(Prediction, '/prom/prediction')
    commands = probe.collect(Twist, '/cmd_vel')
    episodes = probe.collect(String, '/prom_sim/episode')
    with NodeProcess('prom_sim', params=SIM) as sim:
        card = load_card(write_fixture_model(tmp_path / 'model', latent_shape=(32, 8, 8)))
        assert probe.wait_until(lambda: bool(goals), timeout=30), sim.output()
        goal = goals[-1].pose.position
        assert goals[-1].header.frame_id == 'odom'
        # no goal parameters: the planner takes prom_sim's goal, in the odometry frame, from goal_pose
        planner_params = {'use_sim_time': True, 'goal_x': 0.0, 'goal_y': 0.0, 'samples': 500,
                          'latent_shape': str(card.latent_shape), **CAMERA, **LIMITS}
        predictor_params = {'use_sim_time': True, 'model': str(card.root / 'card.json'), 'threads': 1,
                            'publish_filmstrip': False}
        with NodeProcess('prom_predictor', params=predictor_params) as predictor, \
                NodeProcess('mpc_planner', params=planner_params, remaps={'goal_pose': '/prom_sim/goal'}) as planner:
            logs = lambda: f'{sim.output()}\n{predictor.output()}\n{planner.output()}'  # noqa: E731
            assert probe.wait_until(lambda: len(predictions) >= 5, timeout=30), logs()
            assert predictions[-1].model_id == card.id and len(predictions[-1].frames) == card.n_out
            assert probe.wait_until(lambda: any(c.linear.x > 0.05 for c in commands), timeout=20), logs()
            assert probe.wait_until(lambda: bool(episodes), timeout=40), \
                f'no episode end; the robot reached x = {max(o.pose.pose.position.x for o in truth):.2f} m\n{logs()}'
            result = json.loads(episodes[0].data)
            assert result['outcome'] == 'goal', f'{result}\n{logs()}'
            assert "new goal (" in planner.output() and "in 'odom'" in planner.output(), planner.output()
            assert 'pose from odometry' in planner.output(), planner.output()
            # it drove there rather than being placed: the true pose came within prom_sim's 0.25 m goal tolerance
            closest = min(math.hypot(o.pose.pose.position.x - goal.x, o.pose.pose.position.y - goal.y) for o in truth)
            assert closest <= 0.25 + 0.05, closest
            # the predictions are in simulated time: stamped on the simulator's frames, not the wall clock
            assert predictions[-1].header.stamp.sec < 1000
            assert planner.interrupt() == 0, planner.output()
            assert predictor.interrupt() == 0, predictor.output()
        assert sim.interrupt() == 0, sim.output()
