"""A deterministic prom_msgs/Prediction built by the predictor's own message code (index i → the same message in
every process), and a publisher of them.

Run as a script it publishes sample i = 0, 1, 2, ... on /prom/prediction every 50 ms until interrupted; the
contract test receives them in another process, compares each to sample(i) field by field, and decodes it with the
planner's own decoder.
"""
from __future__ import annotations

import numpy as np
import rclpy
from prom_predictor.messages import prediction_message
from prom_predictor.stream import Window
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from prom_msgs.msg import Prediction

SIZE = 64
HORIZON = 10
N_IN = 10
LATENT_SHAPE = (32, 8, 8)
FRAME_PERIOD_NS = 100_000_000
FRAME_ID = 'camera_optical_frame'


def newest_stamp_ns(i: int) -> int:
    return (1000 + i) * 10**9 + 123_456_789


def sample_arrays(i: int) -> tuple[np.ndarray, np.ndarray]:
    """What the model would return: predicted (1, 10, 1, 64, 64) in [0, 1] on exact mono8 levels and a latent."""
    rng = np.random.default_rng(i)
    levels = rng.integers(0, 256, (1, HORIZON, 1, SIZE, SIZE))
    latent = rng.standard_normal((1, *LATENT_SHAPE)).astype(np.float32)
    return (levels / 255.0).astype(np.float32), latent


def sample(i: int) -> Prediction:
    predicted, latent = sample_arrays(i)
    stamps = [newest_stamp_ns(i) - (N_IN - 1 - j) * FRAME_PERIOD_NS for j in range(N_IN)]
    window = Window(frames=np.zeros((1, N_IN, 1, SIZE, SIZE), np.float32), stamps_ns=stamps, epoch=0, index=i)
    return prediction_message(window, predicted, latent, FRAME_PERIOD_NS, f'prom_net-test-{i:04d}', FRAME_ID)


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
