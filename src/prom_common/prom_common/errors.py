"""Base errors of the stack. Each package derives its own few specific classes from `PromError`."""
from __future__ import annotations


class PromError(Exception):
    """An error a user can act on: the message says what was wrong and what to do."""


class ConfigError(PromError):
    """A configuration value (ROS parameter, YAML, command-line option) is invalid."""


class CameraModelError(PromError):
    """The camera intrinsics are missing or unusable, so pixels cannot be put on the floor."""


class FootageError(PromError):
    """Footage cannot be read: a missing path, a folder not in the layout asked for, a broken manifest, a video or
    image its decoder cannot read, or one without frames."""


class DatasetLayoutError(FootageError):
    """A folder is not in the ARM layout (root/<environment>/<trajectory_type>/<video>) or its manifest is broken."""


class VideoDecodeError(FootageError):
    """A video or image OpenCV cannot open or decode, or a video without frames."""
