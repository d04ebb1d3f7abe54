"""Every node publishes /diagnostics (status, rates, rejected-input counts), and bad input is refused with a warning,
counted there, while the node goes on serving good input. The installed nodes over real Fast DDS.
(prom_predictor's own cases are in test_prom_predictor.py.)"""
from __future__ import annotations

import math
import time

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from prom_common.image_encoding import ENCODINGS
from prom_predictor.model_card import load_card
from prom_testing.fixture_model import write_fixture_model
from prom_testing.harness import NodeProcess, last_status, set_parameters
from sensor_msgs.msg import Image
from test_mpc_planner_node import PARAMS as PLANNER
from test_mpc_planner_node import Feeder, camera_info, moving, prediction
from test_prom_predictor import BASE_NS, NS, PERIOD_NS, RELIABLE, image, publish, stamp, start

from prom_msgs.msg import Prediction
from prom_testing import footage

SIM = {'width': 64, 'height': 48, 'step_rate': 20.0, 'real_time_factor': 2.0, 'crossers': 0, 'oracle_steps': 0}


def test_camera_replay_reports_state_rate_and_subscribers(probe, tmp_path):
    folder = footage.write_image_folder(tmp_path / 'pngs', footage.frames(10, 16, 12, 1))
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    params = {'source': folder, 'loop': True, 'fps': 30.0, 'publish_clock': True}
    with NodeProcess('camera_replay', params=params) as node:
        def playing() -> bool:
            s = last_status(diagnostics, 'camera_replay: replay')
            return s is not None and s['state'] == 'playing' and float(s['publish_rate_hz']) > 0
        assert probe.wait_until(playing, 30), node.output()
        assert set_parameters(probe, 'camera_replay', rate=-1.0)[0].successful is False
        assert probe.wait_until(lambda: last_status(diagnostics, 'camera_replay: replay')['parameters_rejected']
                                == '1', 5)
        status = last_status(diagnostics, 'camera_replay: replay')
        assert node.interrupt() == 0, node.output()
    assert float(status['target_rate_hz']) == 30.0 and int(status['frames_sent']) > 0
    assert {'image_subscribers', 'camera_info_subscribers', 'clock_subscribers', 'late_frames'} <= set(status)


def test_prom_sim_rejects_nan_cmd_vel_counts_it_and_still_drives(probe):
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    odom = probe.collect(Odometry, '/odom')
    cmd = probe.publisher(Twist, '/cmd_vel')
    with NodeProcess('prom_sim', params=SIM) as node:
        assert probe.wait_until(lambda: last_status(diagnostics, 'prom_sim: simulation') is not None, 40), \
            node.output()
        bad = Twist()
        bad.linear.x, bad.angular.z = math.nan, math.inf

        def rejected() -> bool:
            cmd.publish(bad)
            return last_status(diagnostics, 'prom_sim: simulation')['cmd_vel_rejected'] != '0'
        assert probe.wait_until(rejected, 10, interval=0.1), node.output()
        assert last_status(diagnostics, 'prom_sim: simulation')['_level'] in ('0', '1')
        assert set_parameters(probe, 'prom_sim', real_time_factor=1000.0)[0].successful is False   # out of range
        assert probe.wait_until(lambda: last_status(diagnostics, 'prom_sim: simulation')['parameters_rejected']
                                == '1', 5)
        good = Twist()
        good.linear.x = 0.3
        start_x = odom[-1].pose.pose.position.x

        def drives() -> bool:
            cmd.publish(good)
            return odom[-1].pose.pose.position.x > start_x + 0.05
        assert probe.wait_until(drives, 20, interval=0.05), node.output()

        def counted_good() -> bool:
            s = last_status(diagnostics, 'prom_sim: simulation')
            return int(s['cmd_vel_received']) > int(s['cmd_vel_rejected']) and s['command_fresh'] == 'true' \
                and s['_level'] == '0'   # WARN lasts one report after the last rejection
        assert probe.wait_until(lambda: drives() and counted_good(), 5, interval=0.05)
        status = last_status(diagnostics, 'prom_sim: simulation')
        assert node.interrupt() == 0, node.output()
        assert 'cmd_vel with NaN/inf dropped' in node.output()
    assert float(status['step_rate_hz']) > 0


def test_mpc_planner_counts_every_kind_of_bad_input_and_still_plans(probe):
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    twists: list = []
    probe.node.create_subscription(Twist, '/cmd_vel', lambda m: twists.append((time.monotonic(), m)), 10)
    goal = probe.publisher(PoseStamped, '/goal_pose')
    with NodeProcess('mpc_planner', params=PLANNER) as node:
        feeder = Feeder(probe)
        try:
            def status() -> dict[str, str]:
                return last_status(diagnostics, 'mpc_planner: planning') or {}

            assert probe.wait_until(lambda: moving(twists) and status().get('status') == 'ok', 30), node.output()
            assert status()['_level'] == '0'
            # a zero focal length, a prediction of the wrong size, a goal in a frame the planner cannot use,
            # an out-of-range parameter
            zero = camera_info(probe)
            zero.k = [0.0] * 9
            feeder.info.publish(zero)
            feeder.predictions.publish(prediction(probe, frames=4))
            wrong = PoseStamped()
            wrong.header.frame_id = 'map'
            goal.publish(wrong)
            assert set_parameters(probe, 'mpc_planner', prediction_timeout=-1.0)[0].successful is False

            def counted() -> bool:
                s = status()
                return (s.get('camera_info_rejected') == '1' and s.get('rejected_frames') == '1'
                        and s.get('goal_rejected') == '1' and s.get('parameters_rejected') == '1')
            assert probe.wait_until(counted, 10), f'{status()}\n{node.output()}'
            since = time.monotonic()
            assert probe.wait_until(lambda: moving(twists, since) and status().get('status') == 'ok', 10), \
                node.output()
            assert node.running()
        finally:
            feeder.close()
        assert node.interrupt() == 0, node.output()


# the sensor_msgs/image_encodings names the predictor does not take, and names that are no encoding at all
UNSUPPORTED = sorted({'rgb16', 'rgba16', 'bgr16', 'bgra16', '8UC1', '8UC3', '16UC1', '16SC1', '32SC1', '32FC3',
                      '64FC1', 'bayer_rggb8', 'bayer_bggr16', 'yuv422', 'yuv422_yuy2', 'nv21', 'nv24', 'jpeg', '',
                      'MONO8'} - set(ENCODINGS))


def test_prom_predictor_drops_each_bad_image_counts_it_and_still_predicts(probe, tmp_path):
    """Every unsupported encoding, a zero and a huge size, a stamp out of order, a repeated one and one in the
    future, between good frames of one stream: each dropped and counted by kind, and the good frames still give
    predictions."""
    card = load_card(write_fixture_model(tmp_path / 'model', latent_shape=(4, 8, 8)))
    predictions = probe.collect(Prediction, '/prom/prediction')
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    node, publisher = start(card, probe, **RELIABLE)
    with node:
        def at(i: int) -> int:
            return BASE_NS + i * PERIOD_NS

        good = [image(i, at(i)) for i in range(30)]
        half = PERIOD_NS // 2
        bad = [image(0, at(11) + half, encoding=e) for e in UNSUPPORTED] + [
            image(0, at(12) + half, data=b''), image(0, at(12) + half, data=b'\0' * 64),   # truncated data
            Image(height=0, width=0, encoding='mono8', step=0),                             # zero size
            Image(height=2**31, width=2**31, encoding='mono8', step=2**31, data=b'\0' * 64),  # huge size
            image(0, at(12) - half), image(0, at(12)),                                       # out of order, repeated
            image(0, (2**31 - 1) * NS)]                                                       # in the future (2038)
        publish(publisher, good[:13] + bad + good[13:])
        newest = at(29)
        done = probe.wait_until(lambda: (last_status(diagnostics, 'prom_predictor: prediction') or {}).get(
            'images_received') == str(30 + len(bad)) and bool(predictions)
            and stamp(predictions[-1].header.stamp) == newest, 15)
        assert done and node.running(), node.output()
        status = last_status(diagnostics, 'prom_predictor: prediction')
        assert node.interrupt() == 0
        log = node.output()
    assert status['dropped_encoding'] == str(len(UNSUPPORTED)), status
    assert status['dropped_size'] == '4' and status['dropped_out_of_order'] == '1', status
    assert status['dropped_duplicate'] == '1' and status['dropped_future'] == '1', status
    assert status['images_accepted'] == '30', status
    assert 'Traceback' not in log
    assert log.count("dropped an image (encoding)") == 1, 'the warning is throttled: one per kind per 5 s'
