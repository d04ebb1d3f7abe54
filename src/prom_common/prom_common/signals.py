"""SIGINT and SIGTERM ask a node to stop cleanly instead of interrupting whatever code runs at that moment.

`stop_on_signals` is what run_node spins under; before it, prom_common.entry (the node executable's first code)
makes a signal exit 0 at once. A second signal raises KeyboardInterrupt at once, for a node that does not stop.
"""
from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
requested = threading.Event()   # set by the first stop signal


def _on_signal(signum: int, frame: FrameType | None) -> None:
    if requested.is_set():
        raise KeyboardInterrupt
    requested.set()


@contextmanager
def held() -> Iterator[None]:
    """SIGINT and SIGTERM held back (blocked) in this thread for the block. A node executable started in it starts
    with them blocked, and prom_common.entry takes them once its handlers are in place: a node stopped at once by
    the one that started it (the stack runner) stops cleanly, even in its interpreter's own start-up."""
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, STOP_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


@contextmanager
def stop_on_signals() -> Iterator[threading.Event]:
    """The event the first SIGINT/SIGTERM sets; the previous handlers are restored and the event cleared
    afterwards."""
    previous = {s: signal.signal(s, _on_signal) for s in STOP_SIGNALS}
    try:
        yield requested
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        requested.clear()
