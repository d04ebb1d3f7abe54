"""The Jazzy way to run a node, once for every node of the stack, with a clean stop on SIGINT and SIGTERM.

`main(args)` of each node file is `return run_node(MyNode, args)`. A PromError while constructing becomes one FATAL
line and exit code 1. A node with a `done` future (a replay reaching the end of its source) exits with its result.
The first SIGINT or SIGTERM only asks the spin loop to end (within POLL_S): the node is destroyed while its context
is still valid, so no timer or thread publishes into a shut-down context, and the exit code is 0 whenever the signal
comes (a construction under way finishes first; before run_node, prom_common.entry makes it exit 0 at once). See
prom_common.signals and docs/reliability.md.
"""
from __future__ import annotations

from collections.abc import Callable

import rclpy
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from prom_common.errors import PromError
from prom_common.signals import stop_on_signals

POLL_S = 0.1  # longest wait between a signal and the end of the spin loop


def run_node(node_cls: Callable[[], Node], args: list[str] | None = None,
             executor: Callable[[], Executor] | None = None) -> int:
    with stop_on_signals() as stop:
        # rclpy's own handlers would shut the context down under running callbacks and threads: ours only ask
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
        node: Node | None = None
        spinner: Executor | None = None
        code = 0
        try:
            node = node_cls()
            spinner = executor() if executor is not None else SingleThreadedExecutor()
            spinner.add_node(node)
            done = getattr(node, 'done', None)
            while not stop.is_set():
                spinner.spin_once(timeout_sec=POLL_S)
                if done is not None and done.done():
                    code = int(done.result() or 0)
                    break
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
                if spinner is not None:   # its guard conditions go now, not in a __del__ after the context is gone
                    spinner.shutdown(timeout_sec=0)
                if node is not None:
                    node.destroy_node()
                rclpy.try_shutdown()
            except KeyboardInterrupt:  # a second signal while shutting down: we are already on the way out
                pass
    return code
