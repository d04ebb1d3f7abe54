"""Base errors of the stack. Each package derives its own few specific classes from `PromError`."""
from __future__ import annotations


class PromError(Exception):
    """An error a user can act on: the message says what was wrong and what to do."""


class ConfigError(PromError):
    """A configuration value (ROS parameter, YAML, command-line option) is invalid."""


class CameraModelError(PromError):
    """The camera intrinsics are missing or unusable, so pixels cannot be put on the floor."""


class FootageError(PromError):
    """Footage cannot be read (or a bag written): a missing path, a folder without footage, a broken manifest, a
    video, image or bag its decoder cannot read, one without frames, a bag without the image topic asked for (or
    with several and none asked)."""


class DatasetLayoutError(FootageError):
    """A path holds no footage, or an ARM-layout folder's manifest is broken."""


class VideoDecodeError(FootageError):
    """A video, image or bag that cannot be opened or decoded (OpenCV, rosbags), or a video without frames."""
