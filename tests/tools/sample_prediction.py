"""A deterministic prom_msgs/Prediction (index i → the same message in every process), and a publisher of them.

Run as a script it publishes sample i = 0, 1, 2, ... on /prom/prediction every 50 ms until interrupted; the
contract test receives them in another process and compares each one, byte for byte, to sample(i).
"""
from __future__ import annotations

import numpy as np
import rclpy
from builtin_interfaces.msg import Duration, Time
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from sensor_msgs.msg import Image

from prom_msgs.msg import Prediction

SIZE = 64
HORIZON = 10
LATENT_SHAPE = (32, 8, 8)
FRAME_PERIOD_NS = 100_000_000


def sample(i: int) -> Prediction:
    rng = np.random.default_rng(i)
    msg = Prediction()
    msg.header.stamp = Time(sec=1000 + i, nanosec=123_456_789)
    msg.header.frame_id = 'camera_optical_frame'
    msg.frame_period = Duration(sec=0, nanosec=FRAME_PERIOD_NS)
    for k in range(HORIZON):
        img = Image()
        t_ns = (1000 + i) * 10**9 + 123_456_789 + (k + 1) * FRAME_PERIOD_NS
        img.header.stamp = Time(sec=t_ns // 10**9, nanosec=t_ns % 10**9)
        img.header.frame_id = msg.header.frame_id
        img.height, img.width, img.encoding, img.is_bigendian, img.step = SIZE, SIZE, 'mono8', 0, SIZE
        img.data = rng.integers(0, 256, SIZE * SIZE, dtype=np.uint8).tobytes()
        msg.frames.append(img)
    msg.latent = rng.standard_normal(int(np.prod(LATENT_SHAPE))).astype(np.float32).tolist()
    msg.latent_shape = list(LATENT_SHAPE)
    msg.model_id = f'prom_net-test-{i:04d}'
    msg.input_stamps = [Time(sec=1000 + i - 1, nanosec=123_456_789 + 10_000_000 * j) for j in range(10)]
    return msg


class SamplePublisher(Node):
    def __init__(self) -> None:
        super().__init__('sample_prediction_publisher')
        self.publisher = self.create_publisher(Prediction, '/prom/prediction', 10)
        self.index = 0
        self.create_timer(0.05, self.publish_next)

    def publish_next(self) -> None:
        self.publisher.publish(sample(self.index))
        self.index += 1


def main() -> None:
    rclpy.init()
    node = SamplePublisher()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
