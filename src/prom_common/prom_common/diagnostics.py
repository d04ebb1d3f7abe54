"""/diagnostics for every node, as diagnostic_updater publishes it (that library is not among the PyPI wheels).

`Diagnostics(node, task, hardware_id, report)` publishes, every `period` s of steady time (so it goes on when sim
time stops), a DiagnosticArray holding one DiagnosticStatus named '<node>: <task>' made from `report()`: a `Report`
(level, one-line message, key → value). `RateMeter` gives event rates, `LatencyStats` duration percentiles;
`diagnostic_status` builds one status.
"""
from __future__ import annotations

import threading
from collections import deque
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

OK, WARN, ERROR, STALE = 0, 1, 2, 3   # diagnostic_msgs/DiagnosticStatus levels


@dataclass
class Report:
    level: int
    message: str
    values: Mapping[str, Any] = field(default_factory=dict)   # floats are written with 2 decimals


def text(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    return f'{value:.2f}' if isinstance(value, float) else str(value)


def diagnostic_status(name: str, hardware_id: str, level: int, message: str,
                      values: list[tuple[str, str]]) -> Any:
    """As diagnostic_updater publishes it: name '<node>: <task>', hardware_id, level, message, key/values."""
    from diagnostic_msgs.msg import DiagnosticStatus, KeyValue

    return DiagnosticStatus(level=bytes([level]), name=name, message=message, hardware_id=hardware_id,
                            values=[KeyValue(key=k, value=v) for k, v in values])


class LatencyStats:
    """Percentiles of the last `window` durations (seconds)."""

    def __init__(self, window: int) -> None:
        self._values: deque[float] = deque(maxlen=window)
        self._lock = threading.Lock()

    def add(self, seconds: float) -> None:
        with self._lock:
            self._values.append(seconds)

    def percentile(self, q: float) -> float:
        with self._lock:
            return float(np.percentile(self._values, q)) if self._values else float('nan')

    def __len__(self) -> int:
        return len(self._values)


class RateMeter:
    """Events per second over the last `span` seconds of a clock the caller supplies (the node's clock, so that
    rates follow simulated time during bag playback)."""

    def __init__(self, span: float = 5.0) -> None:
        self.span = span
        self._times: deque[float] = deque()
        self._lock = threading.Lock()

    def tick(self, now: float) -> None:
        with self._lock:
            self._times.append(now)
            if len(self._times) > 100_000:   # nobody asks for the rate: do not grow without bound
                self._times.popleft()

    def rate(self, now: float) -> float:
        with self._lock:
            while self._times and (self._times[0] < now - self.span or self._times[0] > now):
                self._times.popleft()  # too old, or from before a clock that jumped back
            if len(self._times) < 2:
                return 0.0
            return (len(self._times) - 1) / max(now - self._times[0], 1e-9)


class Diagnostics:
    """Publishes `report()` on /diagnostics every `period` seconds of steady time."""

    def __init__(self, node: Any, task: str, hardware_id: str, report: Callable[[], Report],
                 period: float = 1.0) -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from rclpy.clock import Clock, ClockType

        self._node, self._report, self._array = node, report, DiagnosticArray
        self.name, self.hardware_id = f'{node.get_name()}: {task}', hardware_id
        self._publisher = node.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self._timer = node.create_timer(period, self.publish, clock=Clock(clock_type=ClockType.STEADY_TIME))

    def publish(self) -> None:
        r = self._report()
        status = diagnostic_status(self.name, self.hardware_id, r.level, r.message,
                                   [(k, text(v)) for k, v in r.values.items()])
        array = self._array(status=[status])
        array.header.stamp = self._node.get_clock().now().to_msg()
        self._publisher.publish(array)
