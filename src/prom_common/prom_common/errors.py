"""Base errors of the stack. Each package derives its own few specific classes from `PromError`."""
from __future__ import annotations


class PromError(Exception):
    """An error a user can act on: the message says what was wrong and what to do."""


class ConfigError(PromError):
    """A configuration value (ROS parameter, YAML, command-line option) is invalid."""
