"""The prom_sim node over real Fast DDS: a simulated robot the stack can drive through /cmd_vel."""
from __future__ import annotations

import json

from geometry_msgs.msg import PoseArray, Twist
from nav_msgs.msg import Odometry
from prom_testing.harness import NodeProcess
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String

PARAMS = {'width': 64, 'height': 48, 'step_rate': 20.0, 'real_time_factor': 2.0, 'crossers': 1, 'oracle_steps': 3}


def test_camera_clock_and_ground_truth_are_published(probe):
    images = probe.collect(Image, '/camera/image_raw')
    infos = probe.collect(CameraInfo, '/camera/camera_info')
    clocks = probe.collect(Clock, '/clock')
    crossers = probe.collect(PoseArray, '/prom_sim/crossers')
    future = probe.collect(PoseArray, '/prom_sim/crossers_future')
    with NodeProcess('prom_sim', params=PARAMS) as node:
        assert probe.wait_until(lambda: len(images) >= 10 and len(infos) >= 10 and len(future) >= 3, timeout=40), \
            node.output()
        img, info = images[-1], infos[-1]
        assert (img.width, img.height, img.encoding, len(img.data)) == (64, 48, 'rgb8', 64 * 48 * 3)
        assert img.header.frame_id == info.header.frame_id == 'camera_optical_frame'
        assert (info.width, info.height) == (64, 48) and info.k[0] > 0 and info.k[8] == 1.0
        stamps = [c.clock.sec + c.clock.nanosec * 1e-9 for c in clocks]
        assert stamps == sorted(stamps) and stamps[-1] > stamps[0]
        assert len(crossers[-1].poses) == 1 and len(future[-1].poses) == 3
        assert node.interrupt() == 0, node.output()


def test_cmd_vel_drives_the_ego_and_episodes_are_reported(probe):
    odom = probe.collect(Odometry, '/odom')
    episodes = probe.collect(String, '/prom_sim/episode')
    cmd = probe.publisher(Twist, '/cmd_vel')
    params = {**PARAMS, 'crossers': 0, 'goal_distance': 0.6, 'real_time_factor': 4.0, 'oracle_steps': 0}
    with NodeProcess('prom_sim', params=params) as node:
        assert probe.wait_until(lambda: len(odom) >= 3, timeout=40), node.output()
        forward = Twist()
        forward.linear.x = 0.3

        def drive() -> bool:
            cmd.publish(forward)
            return bool(episodes)

        assert probe.wait_until(drive, timeout=40, interval=0.05), node.output()
        result = json.loads(episodes[0].data)
        assert result['outcome'] == 'goal', result
        assert max(o.pose.pose.position.x for o in odom) > 0.3
        assert node.interrupt() == 0, node.output()
