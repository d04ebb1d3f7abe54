"""The Jazzy way to run a node, once for every node of the stack.

`main(args)` of each node file is `return run_node(MyNode, args)`: rclpy.init, construct, spin inside try, catch
KeyboardInterrupt / ExternalShutdownException, finally destroy_node and try_shutdown. A PromError while constructing
(a bad parameter, a missing model file) becomes one clear FATAL line and exit code 1 instead of a traceback. A node
with a `done` future (e.g. a replay that reaches the end of its source) spins until the future completes and exits
with its result.
"""
from __future__ import annotations

from collections.abc import Callable

import rclpy
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node

from prom_common.errors import PromError


def run_node(node_cls: Callable[[], Node], args: list[str] | None = None,
             executor: Callable[[], Executor] | None = None) -> int:
    rclpy.init(args=args)
    node: Node | None = None
    code = 0
    try:
        node = node_cls()
        spinner = executor() if executor is not None else SingleThreadedExecutor()
        spinner.add_node(node)
        done = getattr(node, 'done', None)
        if done is None:
            spinner.spin()
        else:
            spinner.spin_until_future_complete(done)
            if done.done():
                code = int(done.result() or 0)
    except PromError as e:
        # before the node exists, log under its package's name (what `ros2 run <package> node` shows)
        package = getattr(node_cls, '__module__', 'node').split('.')[0]
        logger = node.get_logger() if node is not None else rclpy.logging.get_logger(package)
        logger.fatal(str(e))
        code = 1
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        try:
            if node is not None:
                node.destroy_node()
            rclpy.try_shutdown()
        except KeyboardInterrupt:  # a second Ctrl-C while shutting down: we are already on the way out
            pass
    return code
