"""Placeholder node: joins the graph, says it is not implemented yet, and exits cleanly on SIGINT."""
from __future__ import annotations

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node


class PlaceholderNode(Node):
    def __init__(self) -> None:
        super().__init__('camera_replay')
        self.get_logger().warning('camera_replay: not yet implemented (placeholder node); waiting for SIGINT')


def main(args: list[str] | None = None) -> None:
    rclpy.init(args=args)
    node = PlaceholderNode()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
