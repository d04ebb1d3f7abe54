"""mpc_planner node in its own process over real Fast DDS: fed synthetic predictions it drives toward the goal,
stops when they stop, resumes when they return, and rejects predictions that do not fit."""
from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator

import numpy as np
import pytest
from builtin_interfaces.msg import Duration
from geometry_msgs.msg import PoseStamped, Twist, TwistStamped
from mpc_planner.config import PlannerConfig
from nav_msgs.msg import Odometry, Path
from prom_common.stamps import ns_of
from prom_testing.boxes import camera_64, render
from prom_testing.harness import NodeProcess, Probe, set_parameters
from rclpy.duration import Duration as RclpyDuration
from sensor_msgs.msg import CameraInfo, Image

from prom_msgs.msg import Prediction, VelocityPlan

CAMERA = camera_64()
TIMEOUT = 0.5
PARAMS = {'goal_x': 2.0, 'goal_y': 0.0, 'prediction_timeout': TIMEOUT, 'samples': 500}
WATCHDOG_BOUND = TIMEOUT + 1.0 / PlannerConfig().control_rate + 0.05   # what issue 12 promises a user


def camera_info(probe: Probe) -> CameraInfo:
    info = CameraInfo()
    info.header.stamp = probe.node.get_clock().now().to_msg()
    info.header.frame_id = 'camera_optical_frame'
    info.width, info.height = CAMERA.width, CAMERA.height
    info.k = list(CAMERA.K)
    return info


def prediction(probe: Probe, frames: int = 10, latent_shape: tuple[int, ...] = (32, 8, 8),
               encoding: str = 'mono8', ahead: float = 0.0) -> Prediction:
    """An empty scene seen by the synthetic camera, stamped now (or `ahead` s later)."""
    msg = Prediction()
    msg.header.stamp = (probe.node.get_clock().now() + RclpyDuration(seconds=ahead)).to_msg()
    msg.header.frame_id = 'camera_optical_frame'
    msg.frame_period = Duration(sec=0, nanosec=100_000_000)
    image = render(CAMERA, [])
    channels = 3 if encoding == 'rgb8' else 1
    for _ in range(frames):
        img = Image()
        img.header = msg.header
        img.height, img.width, img.encoding, img.step = CAMERA.height, CAMERA.width, encoding, CAMERA.width * channels
        img.data = np.repeat(image.reshape(-1), channels).tobytes()
        msg.frames.append(img)
    msg.latent_shape = list(latent_shape)
    msg.latent = [0.0] * int(np.prod(latent_shape))
    msg.model_id = 'synthetic'
    return msg


class Feeder:
    """Publishes camera_info and what `make()` returns (a Prediction, or None for nothing) at 10 Hz."""

    def __init__(self, probe: Probe) -> None:
        self.probe = probe
        self.info = probe.publisher(CameraInfo, '/camera/camera_info')
        self.predictions = probe.publisher(Prediction, '/prom/prediction')
        self.make: Callable[[], Prediction | None] = lambda: prediction(probe)
        self.odometry: Callable[[], Odometry | None] = lambda: None
        self.odometry_publisher = probe.publisher(Odometry, '/odom')
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.wait(0.1):
            self.info.publish(camera_info(self.probe))
            msg = self.make()
            if msg is not None:
                self.predictions.publish(msg)
            odometry = self.odometry()
            if odometry is not None:
                self.odometry_publisher.publish(odometry)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)


@pytest.fixture
def planner(probe: Probe) -> Iterator[tuple[NodeProcess, Feeder, list, list]]:
    twists: list[tuple[float, Twist]] = []
    probe.node.create_subscription(Twist, '/cmd_vel', lambda m: twists.append((time.monotonic(), m)), 10)
    plans = probe.collect(Path, '/mpc/plan')
    velocity_plans = probe.collect(VelocityPlan, '/mpc/velocity_plan')
    # latent_shape pinned (the default takes any), so that a prediction of another shape is one of the bad ones
    with NodeProcess('mpc_planner', params={**PARAMS, 'latent_shape': '[32, 8, 8]'}) as node:
        feeder = Feeder(probe)
        try:
            yield node, feeder, twists, (plans, velocity_plans)
            assert node.interrupt() == 0, node.output()
        finally:
            feeder.close()


def moving(twists: list, since: float = 0.0) -> bool:
    return any(t >= since and m.linear.x > 0.05 for t, m in twists)


def all_stopped_after(twists: list, since: float) -> bool:
    later = [m for t, m in twists if t >= since]
    return bool(later) and all(m.linear.x == 0.0 and m.angular.z == 0.0 for m in later)


def test_drives_toward_the_goal_then_stops_when_predictions_stop_and_resumes(planner, probe):
    node, feeder, twists, (plans, velocity_plans) = planner
    assert probe.wait_until(lambda: moving(twists), timeout=30), f'never drove:\n{node.output()}'
    forward = [m for _, m in twists if m.linear.x > 0.05]
    assert all(abs(m.angular.z) < 0.3 for m in forward), 'the goal is straight ahead: no turning away'
    assert probe.wait_until(lambda: bool(plans) and plans[-1].poses[-1].pose.position.x > 0.05, timeout=5)
    assert plans[-1].header.frame_id == 'base_link'
    # the nominal velocity plan (what an ego-motion-aware predictor reads): every step, forward, the command first
    assert probe.wait_until(lambda: bool(velocity_plans) and velocity_plans[-1].linear_x[0] > 0.05, timeout=5)
    latest = velocity_plans[-1]
    steps = PlannerConfig().time_steps
    assert len(latest.linear_x) == len(latest.angular_z) == steps and latest.header.frame_id == 'base_link'
    assert latest.step.sec == 0 and abs(latest.step.nanosec - PlannerConfig().model_dt * 1e9) < 1
    assert min(latest.linear_x) >= PlannerConfig().vx_min - 1e-6 and max(latest.linear_x) <= PlannerConfig().vx_max
    # it names the prediction it was planned on (the feeder stamps them when it sends them, every 0.1 s)
    planned_on = ns_of(latest.header.stamp) - ns_of(latest.prediction_stamp)
    assert 0 <= planned_on <= TIMEOUT * 1e9, planned_on

    logged_before = len(node.output())   # at start-up the same line may come once (camera_info before predictions)
    feeder.make = lambda: None
    stopped_at = time.monotonic()
    # zero velocity once the newest prediction is older than the timeout: within the timeout, one control period and
    # 50 ms of the last prediction sent (which is at most stopped_at), and from then on
    bound = stopped_at + WATCHDOG_BOUND
    assert probe.wait_until(lambda: time.monotonic() > bound + 0.5, timeout=10)
    first_zero = next((t for t, m in twists if t >= stopped_at and m.linear.x == 0.0 and m.angular.z == 0.0), None)
    assert first_zero is not None, f'kept driving without predictions:\n{node.output()}'
    assert first_zero <= bound, f'zero velocity {first_zero - stopped_at:.3f} s after the last prediction'
    assert all_stopped_after(twists, first_zero), f'drove again without predictions:\n{node.output()}'
    assert ns_of(velocity_plans[-1].prediction_stamp) == 0, 'a stop is planned on no prediction'
    said = node.output()[logged_before:].count('no prediction newer than prediction_timeout')
    assert said == 1, f'say it once, not every cycle:\n{node.output()}'

    feeder.make = lambda: prediction(probe)
    resumed_at = time.monotonic()
    assert probe.wait_until(lambda: moving(twists, resumed_at), timeout=10), f'did not resume:\n{node.output()}'


@pytest.mark.parametrize('bad, reason', [
    (dict(frames=4), 'frames'),
    (dict(latent_shape=(16, 4, 4)), 'latent'),
    (dict(encoding='rgb8'), 'encoding'),
    (dict(ahead=10.0), 'stamp'),   # a clock not shared (use_sim_time on one side only)
])
def test_bad_predictions_are_rejected_and_count_as_none(planner, probe, bad, reason):
    node, feeder, twists, _ = planner
    assert probe.wait_until(lambda: moving(twists), timeout=30), f'never drove:\n{node.output()}'
    feeder.make = lambda: prediction(probe, **bad)
    switched = time.monotonic()
    settle = switched + TIMEOUT + 1.0
    assert probe.wait_until(lambda: all_stopped_after(twists, settle) and time.monotonic() > settle + 0.5,
                            timeout=10), f'drove on bad predictions:\n{node.output()}'
    assert node.running()
    assert f'rejected prediction ({reason}' in node.output()


def test_odometry_places_the_robot_goals_may_be_in_the_odom_frame_and_cmd_vel_can_be_stamped(probe):
    commands = probe.collect(TwistStamped, '/cmd_vel')
    velocity_plans = probe.collect(VelocityPlan, '/mpc/velocity_plan')
    goals = probe.publisher(PoseStamped, '/goal_pose')

    def odometry() -> Odometry:   # the robot stands at (1, 0.5) in odom, facing +y
        msg = Odometry()
        msg.header.stamp, msg.header.frame_id, msg.child_frame_id = probe.node.get_clock().now().to_msg(), 'odom', \
            'base_link'
        msg.pose.pose.position.x, msg.pose.pose.position.y = 1.0, 0.5
        msg.pose.pose.orientation.z = msg.pose.pose.orientation.w = 0.5 ** 0.5
        return msg

    def goal() -> PoseStamped:    # 1 m along +x in odom: to the robot's right
        msg = PoseStamped()
        msg.header.frame_id = 'odom'
        msg.pose.position.x, msg.pose.position.y = 2.0, 0.5
        return msg

    with NodeProcess('mpc_planner', params={**PARAMS, 'enable_stamped_cmd_vel': True}) as node:
        feeder = Feeder(probe)
        feeder.odometry = odometry
        try:
            assert probe.wait_until(lambda: 'pose from odometry' in node.output(), timeout=30), node.output()

            def goal_taken() -> bool:
                goals.publish(goal())
                return "new goal (2.00, 0.50) in 'odom'" in node.output()

            assert probe.wait_until(goal_taken, timeout=20, interval=0.5), node.output()
            turning_right = lambda: any(m.twist.angular.z < -0.3 for m in commands[-5:])   # noqa: E731
            assert probe.wait_until(turning_right, timeout=20), node.output()
            assert all(m.header.frame_id == 'base_link' for m in commands)
            assert commands[-1].header.stamp.sec > 0
            # the cycle's command and its plans carry one stamp: a command is found in mpc/velocity_plan by it
            stamps = {ns_of(m.header.stamp) for m in velocity_plans}
            assert all(ns_of(m.header.stamp) in stamps for m in commands[:-3]), 'a command without its plan'
            assert not any(m.twist.angular.z > 0.3 for m in commands[-5:]), 'the goal is to the right'
            feeder.odometry = lambda: None   # odometry stops: the planner says it dead-reckons
            assert probe.wait_until(lambda: 'dead-reckoning' in node.output(), timeout=10), node.output()
            assert node.interrupt() == 0, node.output()
        finally:
            feeder.close()


def test_critics_read_their_nested_parameters_from_yaml_and_switch_on_and_off_at_run_time(probe, tmp_path):
    params_file = tmp_path / 'mpc_planner.yaml'
    params_file.write_text('mpc_planner:\n  ros__parameters:\n    goal_angle:\n      enabled: false\n'
                           '    obstacles:\n      collision_cost: 500.0\n')
    scoring = 'critics goal, obstacles, area_growth, path_align, smoothness, prefer_forward;'   # no goal_angle
    with NodeProcess('mpc_planner', args=['--ros-args', '--params-file', str(params_file)], params=PARAMS) as node:
        assert probe.wait_until(lambda: scoring in node.output(), timeout=30), node.output()
        changed = set_parameters(probe, 'mpc_planner', **{'goal_angle.enabled': True, 'goal.cost_weight': 5.0})
        assert [r.successful for r in changed] == [True, True], [r.reason for r in changed]
        [bad] = set_parameters(probe, 'mpc_planner', **{'obstacles.cost_weight': -1.0})
        assert not bad.successful and 'obstacles.cost_weight' in bad.reason
        [frozen] = set_parameters(probe, 'mpc_planner', critics=['goal'])
        assert not frozen.successful and 'read-only' in frozen.reason, 'critics are chosen at start-up'
        assert node.running() and node.interrupt() == 0, node.output()


def test_plan_on_prediction_plans_on_each_prediction_at_once_and_the_timer_keeps_the_watchdog(probe):
    """A 1 Hz control timer: on the timer alone at most one in ten of the 10 Hz predictions would be planned on, a
    command coming up to a second after its prediction; with plan_on_prediction each one is, at once."""
    velocity_plans: list[tuple[float, VelocityPlan]] = []
    probe.node.create_subscription(VelocityPlan, '/mpc/velocity_plan',
                                   lambda m: velocity_plans.append((time.monotonic(), m)), 10)
    twists: list[tuple[float, Twist]] = []
    probe.node.create_subscription(Twist, '/cmd_vel', lambda m: twists.append((time.monotonic(), m)), 10)
    control_rate = 1.0
    with NodeProcess('mpc_planner', params={**PARAMS, 'control_rate': control_rate,
                                            'plan_on_prediction': True}) as node:
        feeder = Feeder(probe)
        sent: dict[int, float] = {}   # prediction stamp → when it was sent

        def make() -> Prediction:
            msg = prediction(probe)
            sent[ns_of(msg.header.stamp)] = time.monotonic()
            return msg

        feeder.make = make
        try:
            assert probe.wait_until(lambda: moving(twists), timeout=30), f'never drove:\n{node.output()}'
            since = time.monotonic()
            assert probe.wait_until(lambda: time.monotonic() > since + 3.0, timeout=5)
            window = {s: t for s, t in sent.items() if since <= t < since + 2.5}
            first: dict[int, float] = {}
            for t, m in velocity_plans:
                first.setdefault(ns_of(m.prediction_stamp), t)
            delays = sorted(first[s] - t for s, t in window.items() if s in first)
            assert len(delays) >= 0.8 * len(window), f'{len(delays)} of {len(window)} predictions planned on'
            assert delays[len(delays) // 2] < 0.25 / control_rate, delays   # the timer alone: 0.5 s on average

            feeder.make = lambda: None   # the watchdog stays on the timer: zero velocity within its bound
            stopped_at = time.monotonic()
            bound = stopped_at + TIMEOUT + 1.0 / control_rate + 0.05
            assert probe.wait_until(lambda: time.monotonic() > bound + 1.0 / control_rate, timeout=5)
            first_zero = next((t for t, m in twists if t >= stopped_at and m.linear.x == m.angular.z == 0.0), None)
            assert first_zero is not None and first_zero <= bound, f'kept driving:\n{node.output()}'
            assert all_stopped_after(twists, first_zero), f'drove again without predictions:\n{node.output()}'
            assert node.interrupt() == 0, node.output()
        finally:
            feeder.close()
