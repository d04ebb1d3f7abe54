"""Fuzzing every subscriber over real Fast DDS: hypothesis draws messages (bogus and real encodings, zero and huge
sizes, wrong steps, truncated data, NaN/inf, stamps from 1970 to the far future, predictions of any shape), a probe
publishes them to the installed node, and afterwards the node must still be running, have written no traceback, and
serve good input as before. Bounded: MAX_EXAMPLES messages per subscriber, a few seconds each.
"""
from __future__ import annotations

import time

import numpy as np
import pytest
from builtin_interfaces.msg import Duration, Time
from geometry_msgs.msg import PoseStamped, Twist
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from nav_msgs.msg import Odometry
from prom_predictor.model_card import load_card
from prom_testing.boxes import render
from prom_testing.fixture_model import write_ego_fixture_model, write_fixture_model
from prom_testing.harness import NodeProcess
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, Image
from test_mpc_planner_node import CAMERA, Feeder, moving
from test_mpc_planner_node import PARAMS as PLANNER
from test_prom_predictor import BASE_NS, PERIOD_NS, H, W, image

from prom_msgs.msg import Prediction, VelocityPlan

MAX_EXAMPLES = 150
FUZZ = settings(max_examples=MAX_EXAMPLES, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
ENCODINGS = st.sampled_from(['mono8', 'mono16', '32FC1', 'rgb8', 'bgr8', 'rgba8', 'bgra8', '16UC1', 'yuv422',
                             'bayer_rggb8', '', 'mono8\0', 'ünïcode'])
FLOATS = st.floats(allow_nan=True, allow_infinity=True, width=64)


def stamps() -> st.SearchStrategy[Time]:
    return st.builds(Time, sec=st.integers(-2**31, 2**31 - 1), nanosec=st.integers(0, 2**32 - 1))


@st.composite
def images(draw: st.DrawFn) -> Image:
    width, height = draw(st.sampled_from([0, 1, 7, 64, 128, 2**31 - 1, 2**32 - 1])), draw(
        st.sampled_from([0, 1, 5, 64, 96, 2**32 - 1]))
    data = draw(st.one_of(st.binary(max_size=512), st.just(bytes(min(width * height * 4, 200_000)))))
    if draw(st.booleans()):   # NaN/inf pixels in a float image
        data = np.full(min(width * height, 50_000), draw(st.sampled_from([np.nan, np.inf, -np.inf])),
                       np.float32).tobytes()
    msg = Image(height=height, width=width, encoding=draw(ENCODINGS), is_bigendian=draw(st.integers(0, 1)),
                step=draw(st.integers(0, 2**32 - 1)) if draw(st.booleans()) else width * draw(st.integers(0, 4)),
                data=data)
    msg.header.stamp, msg.header.frame_id = draw(stamps()), draw(st.text(max_size=8))
    return msg


@st.composite
def predictions(draw: st.DrawFn) -> Prediction:
    msg = Prediction()
    msg.header.stamp = draw(stamps())
    msg.header.frame_id = draw(st.sampled_from(['camera_optical_frame', '', 'map']))
    msg.frame_period = Duration(sec=draw(st.integers(-5, 5)), nanosec=draw(st.integers(0, 999_999_999)))
    for _ in range(draw(st.integers(0, 12))):
        msg.frames.append(draw(images()))
    shape = draw(st.lists(st.integers(0, 40), max_size=4))
    msg.latent_shape = shape
    msg.latent = draw(st.lists(st.floats(width=32), max_size=300))
    msg.model_id = draw(st.text(max_size=10))
    if draw(st.booleans()):   # the motion a conditioned model was given: any length, NaN/inf
        msg.motion = draw(st.lists(st.floats(width=32), max_size=60))
        msg.plan_stamp = draw(stamps())
    return msg


@st.composite
def camera_infos(draw: st.DrawFn) -> CameraInfo:
    info = CameraInfo(width=draw(st.integers(0, 2**32 - 1)), height=draw(st.integers(0, 2**32 - 1)))
    info.k = draw(st.lists(FLOATS, min_size=9, max_size=9))
    return info


@st.composite
def twists(draw: st.DrawFn) -> Twist:
    t = Twist()
    t.linear.x, t.linear.y, t.angular.z = draw(FLOATS), draw(FLOATS), draw(FLOATS)
    return t


@st.composite
def goals(draw: st.DrawFn) -> PoseStamped:
    goal = PoseStamped()
    goal.header.frame_id = draw(st.sampled_from(['', 'base_link', 'map', 'odom']))
    goal.pose.position.x, goal.pose.position.y = draw(FLOATS), draw(FLOATS)
    return goal


@st.composite
def odometries(draw: st.DrawFn) -> Odometry:
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id = draw(stamps()), draw(st.sampled_from(['odom', '', 'map']))
    position, orientation = msg.pose.pose.position, msg.pose.pose.orientation
    position.x, position.y = draw(FLOATS), draw(FLOATS)
    orientation.x, orientation.y, orientation.z, orientation.w = (draw(FLOATS) for _ in range(4))
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = draw(FLOATS), draw(FLOATS)
    return msg


def fuzz(publisher, strategy: st.SearchStrategy) -> None:
    @FUZZ
    @given(strategy)
    def send(msg) -> None:
        publisher.publish(msg)
        time.sleep(0.003)
    send()


def no_traceback(node: NodeProcess) -> None:
    assert node.running(), node.output()
    assert 'Traceback' not in node.output(), node.output()


def test_fuzzed_images_never_stop_the_predictor(probe, tmp_path):
    card = load_card(write_fixture_model(tmp_path / 'model', latent_shape=(4, 8, 8)))
    predictions = probe.collect(Prediction, '/prom/prediction')
    with NodeProcess('prom_predictor', params={'model': str(card.root / 'card.json')}) as node:
        publisher = probe.publisher(Image, '/camera/image_raw', 100)
        assert probe.wait_until(lambda: publisher.get_subscription_count() > 0 or not node.running(), 30)
        # matched on our side is not matched on the node's: until a known-bad image comes back as a warning, the
        # fuzz could be lost to discovery on a loaded machine and prove nothing
        bad = Image(encoding='mono8', width=4, height=4, step=4)   # no pixels

        def heard() -> bool:
            publisher.publish(bad)
            return 'dropped an image' in node.output()
        assert probe.wait_until(heard, 30, interval=0.1), 'the node never heard a bad image'
        fuzz(publisher, images())
        no_traceback(node)
        start = len(predictions)
        base = BASE_NS * 2   # newer than any fuzzed stamp the buffer may hold: a fresh stream

        def served() -> bool:
            served.i += 1
            publisher.publish(image(served.i, base + served.i * PERIOD_NS))
            return len(predictions) > start
        served.i = 0
        assert probe.wait_until(served, 20, interval=0.03), node.output()
        no_traceback(node)
        assert node.interrupt() == 0, node.output()


@st.composite
def velocity_plans(draw: st.DrawFn) -> VelocityPlan:
    msg = VelocityPlan()
    msg.header.stamp = draw(stamps())
    msg.step = Duration(sec=draw(st.integers(-5, 5)), nanosec=draw(st.integers(0, 999_999_999)))
    msg.linear_x = draw(st.lists(st.floats(width=32), max_size=40))
    msg.angular_z = draw(st.lists(st.floats(width=32), max_size=40))
    return msg


@pytest.fixture(scope='module')
def ego_card(tmp_path_factory):
    return load_card(write_ego_fixture_model(tmp_path_factory.mktemp('ego'), n_in=3, n_out=2, size=16))


@pytest.mark.parametrize('topic, kind, strategy', [
    ('/odom', Odometry, odometries()),
    ('/mpc/velocity_plan', VelocityPlan, velocity_plans()),
    ('/camera/camera_info', CameraInfo, camera_infos()),
], ids=['odom', 'velocity_plan', 'camera_info'])
def test_fuzzed_motion_input_never_stops_a_conditioned_predictor(probe, ego_card, topic, kind, strategy):
    """An ego-warp model's node fuzzed on what it is conditioned on: still running, and predicting on good input."""
    predictions = probe.collect(Prediction, '/prom/prediction')
    with NodeProcess('prom_predictor', params={'model': str(ego_card.root / 'card.json'), 'backend': 'onnxruntime',
                                               'threads': 1}) as node:
        publisher = probe.publisher(kind, topic, 10)
        images, infos = probe.publisher(Image, '/camera/image_raw', 10), probe.publisher(CameraInfo,
                                                                                         '/camera/camera_info', 10)
        assert probe.wait_until(lambda: publisher.get_subscription_count() > 0 or not node.running(), 30)
        # The publisher matching the node is not the node matching the publisher: until a known-bad message comes
        # back as a warning, a fuzz sent now could be lost to discovery on a loaded machine and prove nothing.
        bad = kind()   # an empty velocity plan, a camera_info with no size; odometry with a NaN twist
        if kind is Odometry:
            bad.twist.twist.linear.x = float('nan')

        def heard() -> bool:
            publisher.publish(bad)
            return 'dropped' in node.output()
        assert probe.wait_until(heard, 30, interval=0.1), f'{topic}: the node never heard a bad message'
        fuzz(publisher, strategy)
        no_traceback(node)
        good = CameraInfo(width=W, height=H, k=[100.0, 0.0, (W - 1) / 2, 0.0, 100.0, (H - 1) / 2, 0.0, 0.0, 1.0])

        def served() -> bool:
            served.i += 1
            infos.publish(good)
            images.publish(image(served.i, BASE_NS * 2 + served.i * PERIOD_NS))
            return any(len(p.motion) == 2 * (ego_card.n_in + ego_card.n_out) for p in predictions)
        served.i = 0
        assert probe.wait_until(served, 30, interval=0.03), node.output()
        no_traceback(node)
        assert node.interrupt() == 0, node.output()


@pytest.mark.parametrize('topic, kind, strategy, warned, params', [
    ('/prom/prediction', Prediction, predictions(), 'rejected prediction', {}),
    ('/camera/camera_info', CameraInfo, camera_infos(), 'camera_info', {}),
    ('/goal_pose', PoseStamped, goals(), 'goal', {}),
    ('/odom', Odometry, odometries(), 'odometry dropped', {}),
    # the planner subscribes to the camera itself when it tracks obstacles without PROM-Net
    ('/camera/image_raw', Image, images(), 'camera image dropped', {'obstacle_predictor': 'constant_velocity'}),
], ids=['prediction', 'camera_info', 'goal_pose', 'odom', 'image'])
def test_fuzzed_input_never_stops_the_planner(probe, topic, kind, strategy, warned, params):
    """Fuzzed while it plans (fed predictions and camera_info): no NaN/inf cmd_vel ever, and it drives again."""
    twists_seen: list = []
    probe.node.create_subscription(Twist, '/cmd_vel', lambda m: twists_seen.append((time.monotonic(), m)), 10)
    with NodeProcess('mpc_planner', params={**PLANNER, **params}) as node:
        publisher = probe.publisher(kind, topic, 10)
        goal_publisher = probe.publisher(PoseStamped, '/goal_pose', 10)
        assert probe.wait_until(lambda: publisher.get_subscription_count() > 0 or not node.running(), 30)
        feeder = Feeder(probe)
        good_goal = PoseStamped()
        good_goal.pose.position.x = 2.0

        def fed(since: float) -> bool:
            if kind is Image:   # the tracker needs camera frames of its own
                publisher.publish(camera_frame(probe))
            if kind is Odometry or kind is PoseStamped or since > 0:
                # the goal set at the start went into the frame of the first fuzzed odometry the planner took, and
                # a fuzzed goal may have been taken: a reachable one, 2 m ahead of the good odometry fed from now.
                # After the fuzz, for every topic: on a loaded machine the fuzz can outlast the drive to the first
                # goal, and a planner that has arrived rightly stands still; 2 m ahead of it, it must drive again
                goal_publisher.publish(good_goal)
            return moving(twists_seen, since)
        try:
            assert probe.wait_until(lambda: fed(0.0), 30, interval=0.1), node.output()
            fuzz(publisher, strategy)
            no_traceback(node)
            assert probe.wait_until(lambda: warned in node.output(), 5), f'the fuzzed {topic} never arrived'
            if kind is Odometry:
                feeder.odometry = lambda: good_odometry(probe)
                good_goal.header.frame_id = 'odom'
            since = time.monotonic()
            assert probe.wait_until(lambda: fed(since), 30, interval=0.1), node.output()
        finally:
            feeder.close()
        no_traceback(node)
        assert node.interrupt() == 0, node.output()
    nan = [m for _, m in twists_seen if not np.isfinite([m.linear.x, m.angular.z]).all()]
    assert not nan, f'{len(nan)} NaN/inf cmd_vel of {len(twists_seen)}: {nan[0]}'


def good_odometry(probe) -> Odometry:
    """At the odometry frame's origin, standing, stamped now."""
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id = probe.node.get_clock().now().to_msg(), 'odom'
    msg.pose.pose.orientation.w = 1.0
    return msg


def camera_frame(probe) -> Image:
    """The empty floor as the planner's synthetic camera sees it, stamped now."""
    frame = render(CAMERA, [])
    msg = Image(height=CAMERA.height, width=CAMERA.width, encoding='mono8', step=CAMERA.width, data=frame.tobytes())
    msg.header.stamp = probe.node.get_clock().now().to_msg()
    msg.header.frame_id = 'camera_optical_frame'
    return msg


def test_fuzzed_cmd_vel_never_stops_the_simulator(probe):
    odom = probe.collect(Odometry, '/odom')
    params = {'width': 64, 'height': 48, 'step_rate': 20.0, 'real_time_factor': 2.0, 'crossers': 0}
    with NodeProcess('prom_sim', params=params) as node:
        publisher = probe.publisher(Twist, '/cmd_vel', qos_profile_sensor_data)
        assert probe.wait_until(lambda: len(odom) >= 3 or not node.running(), 40), node.output()
        # best effort: what goes out before the subscription is matched is lost (it was, once, in make test)
        assert probe.wait_until(lambda: publisher.get_subscription_count() > 0, 30), node.output()
        fuzz(publisher, twists())
        no_traceback(node)
        assert probe.wait_until(lambda: 'cmd_vel with NaN/inf dropped' in node.output(), 5), node.output()
        count = len(odom)
        assert probe.wait_until(lambda: len(odom) > count + 5, 10), node.output()
        pose = odom[-1].pose.pose.position
        assert np.isfinite([pose.x, pose.y]).all(), 'a fuzzed command made the simulated world non-finite'
        no_traceback(node)
        assert node.interrupt() == 0, node.output()
