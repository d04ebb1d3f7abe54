"""SIGINT and SIGTERM ask a node to stop cleanly instead of interrupting whatever code runs at that moment.

`stop_on_signals` is what run_node spins under. `keep_early_stops`, called on importing prom_common, covers the
imports of a node's executable before run_node (0.3–0.8 s): a signal then is kept and the node exits 0 without
starting. A second signal raises KeyboardInterrupt at once, for a node that does not stop; once the node has
been cleaned up, `ignore_late_stops` keeps a late signal from turning the exit into -2/-15.
"""
from __future__ import annotations

import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import PurePath
from types import FrameType

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
requested = threading.Event()   # set by the first stop signal


def _on_signal(signum: int, frame: FrameType | None) -> None:
    if requested.is_set():
        raise KeyboardInterrupt
    requested.set()


def is_node_executable(argv0: str) -> bool:
    """True for an installed node, `<prefix>/lib/<package>/node` (what `ros2 run <package> node` starts)."""
    parts = PurePath(argv0).parts
    return len(parts) >= 3 and parts[-1] == 'node' and parts[-3] == 'lib'


def keep_early_stops() -> None:
    if threading.current_thread() is threading.main_thread() and is_node_executable(sys.argv[0]):
        for s in STOP_SIGNALS:
            signal.signal(s, _on_signal)


def ignore_late_stops() -> None:
    """A node executable that has cleaned up is on its way out: a SIGINT/SIGTERM now (Python's finalisation puts
    back the default handlers, which would end a clean exit as -2/-15) is ignored."""
    if threading.current_thread() is threading.main_thread() and is_node_executable(sys.argv[0]):
        for s in STOP_SIGNALS:
            signal.signal(s, signal.SIG_IGN)


@contextmanager
def stop_on_signals() -> Iterator[threading.Event]:
    """The event the first SIGINT/SIGTERM sets (it may be set already, by a signal during imports); the previous
    handlers are restored and the event cleared afterwards."""
    previous = {s: signal.signal(s, _on_signal) for s in STOP_SIGNALS}
    try:
        yield requested
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        requested.clear()
