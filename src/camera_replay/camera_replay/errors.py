"""What can go wrong when replaying or converting footage: each error says what was wrong and what to do."""
from __future__ import annotations

from prom_common.errors import PromError


class SourceError(PromError):
    """A source cannot be played: missing, of an unknown kind, unreadable by its decoder, or without any frame."""


class BagError(SourceError):
    """A rosbag2 cannot be read (truncated, corrupt) or lacks the image topic asked for."""


class ConvertError(PromError):
    """A conversion cannot be done as asked (output exists, unknown output kind, cannot be written)."""
