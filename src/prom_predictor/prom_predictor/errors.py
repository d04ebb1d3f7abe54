"""Errors of prom_predictor: each says what was wrong and what to do."""
from __future__ import annotations

from prom_common.errors import ConfigError, PromError

__all__ = ['ConditioningError', 'ConfigError', 'ModelCardError', 'PromError']


class ModelCardError(PromError):
    """A model card or one of its files is missing, malformed, or does not match its recorded hash."""


class ConditioningError(PromError):
    """A model conditioned on the robot's motion (or the ego-warped frame) was run without it, or with the wrong
    shape."""
