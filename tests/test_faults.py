"""Faults of the running stack over real Fast DDS: a predictor killed under the planner, a camera that stops.

camera_replay loops a still scene into prom_predictor (the shipped model) and mpc_planner, as in the stack.
"""
from __future__ import annotations

import signal
import time

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from mpc_planner.config import PlannerConfig
from prom_testing.harness import NodeProcess, last_status
from test_mpc_planner_node import PARAMS as PLANNER

from prom_msgs.msg import Prediction
from prom_testing import footage

CONTROL_PERIOD = 1.0 / PlannerConfig().control_rate
STOP_BOUND = PLANNER['prediction_timeout'] + CONTROL_PERIOD + 0.05   # what the issue asks of the watchdog


K = [120.0, 0.0, 79.5, 0.0, 120.0, 59.5, 0.0, 0.0, 1.0]


def still_scene(folder):
    frame = np.full((120, 160, 3), 110, np.uint8)
    frame[80:, :] = 70   # a floor
    return footage.write_image_folder(folder, [frame] * 10)


def zero(m: Twist) -> bool:
    return m.linear.x == 0.0 and m.angular.z == 0.0


def commanding(twists: list, since: float = 0.0) -> bool:
    """The planner plans (a non-zero command) after `since`: how far it drives depends on what the model sees."""
    return any(t >= since and not zero(m) for t, m in twists)


def test_planner_stops_within_the_watchdog_bound_when_the_predictor_is_killed_and_resumes(probe, tmp_path):
    twists: list = []
    probe.node.create_subscription(Twist, '/cmd_vel', lambda m: twists.append((time.monotonic(), m)), 50)
    replay = {'source': still_scene(tmp_path / 'scene'), 'loop': True, 'fps': 30.0, 'camera_k': K}
    with NodeProcess('camera_replay', params=replay) as camera, NodeProcess('mpc_planner', params=PLANNER) as planner:
        predictor = NodeProcess('prom_predictor')
        with predictor:
            assert probe.wait_until(lambda: commanding(twists), 60), planner.output() + predictor.output()
            predictor.proc.send_signal(signal.SIGKILL)
            killed = time.monotonic()
            predictor.proc.wait()
            assert probe.wait_until(lambda: time.monotonic() > killed + STOP_BOUND + 1.0, 5)
        after = [(t, m) for t, m in twists if t > killed]
        first_zero = next((t for t, m in after if zero(m)), None)
        assert first_zero is not None, planner.output()
        stopped_in = first_zero - killed
        assert stopped_in <= STOP_BOUND, f'zero velocity {stopped_in:.3f} s after the kill, bound {STOP_BOUND:.3f} s'
        assert all(zero(m) for t, m in after if t >= first_zero), 'drove again without a predictor'
        with NodeProcess('prom_predictor') as second:
            restarted = time.monotonic()
            assert probe.wait_until(lambda: commanding(twists, restarted), 60), planner.output() + second.output()
            assert second.interrupt() == 0, second.output()
        assert planner.interrupt() == 0 and camera.interrupt() == 0, planner.output()
    print(f'planner at zero velocity {stopped_in * 1e3:.0f} ms after SIGKILL of the predictor '
          f'(bound {STOP_BOUND * 1e3:.0f} ms)')


def test_a_camera_that_stops_turns_the_predictor_to_warn_and_no_stale_prediction_goes_out(probe, tmp_path):
    predictions = probe.collect(Prediction, '/prom/prediction')
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    name = 'prom_predictor: prediction'
    with NodeProcess('prom_predictor', params={'input_timeout': 1.0}) as predictor:
        replay = {'source': still_scene(tmp_path / 'scene'), 'loop': True, 'fps': 30.0}
        with NodeProcess('camera_replay', params=replay) as camera:
            assert probe.wait_until(lambda: len(predictions) >= 3, 60), predictor.output() + camera.output()
            assert probe.wait_until(lambda: (last_status(diagnostics, name) or {}).get('_level') == '0', 10)
            camera.proc.send_signal(signal.SIGKILL)
            stopped = time.monotonic()
        settled = len(predictions)
        arrived_at = time.monotonic()
        assert probe.wait_until(lambda: (last_status(diagnostics, name) or {}).get('_level') == '1', 5), \
            predictor.output()
        warned_in = time.monotonic() - stopped
        time.sleep(1.0)
        assert len(predictions) <= settled + 1, 'predictions kept coming after the camera stopped'
        status = last_status(diagnostics, name)
        assert 'no image for' in status['_message'], status
        assert predictor.interrupt() == 0, predictor.output()
    print(f'predictor WARN {warned_in:.2f} s after the camera stopped (input_timeout 1.0 s, diagnostics every 1 s); '
          f'{len(predictions) - settled} prediction(s) after {arrived_at - stopped:.2f} s')
