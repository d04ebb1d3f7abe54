"""Stamps: integer nanoseconds ⇄ builtin_interfaces Time / Duration, and seconds.

The stack keeps stamps as integer nanoseconds, so 30 Hz stamps land on 10 Hz ticks without float error.
"""
from __future__ import annotations

from typing import Any

NS = 1_000_000_000


def to_time(ns: int, time_type: Any = None) -> Any:
    """ns → a builtin_interfaces/Time (or `time_type`: Duration, or rosbags' Time class), sec and nanosec split."""
    if time_type is None:
        from builtin_interfaces.msg import Time

        time_type = Time
    return time_type(sec=int(ns) // NS, nanosec=int(ns) % NS)


def to_duration(ns: int) -> Any:
    from builtin_interfaces.msg import Duration

    return to_time(ns, Duration)


def ns_of(stamp: Any) -> int:
    """builtin_interfaces Time or Duration → ns."""
    return int(stamp.sec) * NS + int(stamp.nanosec)


def seconds(stamp: Any) -> float:
    """builtin_interfaces Time or Duration → seconds."""
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)


def ns_from_seconds(s: float) -> int:
    return int(round(s * 1e9))
