"""Frames as numpy arrays with their ROS encoding, and the conversions (encoding, size) the replay applies to them.

A frame's `image` is (H, W) for single-channel encodings and (H, W, C) otherwise, in the dtype the encoding names
(prom_common.image_encoding).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from prom_common.image_encoding import ENCODINGS

OUTPUT_ENCODINGS = ('passthrough', 'mono8', 'bgr8', 'rgb8')


@dataclass
class Frame:
    """One image of a source, with where it is in the source's own time line."""

    image: np.ndarray          # (H, W) or (H, W, C)
    encoding: str
    media_time: float          # seconds since the source's first frame (index / fps, or bag stamp - first stamp)
    clip: str = ''             # which video / image / bag it comes from (ARM folders play several videos)
    index: int = 0             # position in the source, from 0
    recorded_stamp_ns: int | None = None    # header.stamp as recorded (bags only)
    frame_id: str = ''                      # frame_id as recorded (bags only)
    compressed: tuple[str, bytes] | None = None   # (format, data) as recorded (CompressedImage bags only)

    @property
    def height(self) -> int:
        return int(self.image.shape[0])

    @property
    def width(self) -> int:
        return int(self.image.shape[1])


def convert_encoding(image: np.ndarray, encoding: str, target: str) -> tuple[np.ndarray, str]:
    """Convert to `target` ('passthrough' keeps the image as it is). ValueError for a conversion that makes no sense."""
    if target in ('passthrough', encoding):
        return image, encoding
    import cv2

    colour_in, colour_out = _cv2_colour(encoding), _cv2_colour(target) if target in OUTPUT_ENCODINGS else None
    if colour_in is None or colour_out is None:
        raise ValueError(f"cannot convert '{encoding}' images to '{target}' (8-bit colour or mono8 sources only)")
    if colour_in == colour_out:
        return image, target
    code = getattr(cv2, f'COLOR_{colour_in}2{colour_out}')
    return cv2.cvtColor(image, code), target


def _cv2_colour(encoding: str) -> str | None:
    """The name OpenCV's COLOR_* codes give an 8-bit encoding ('BGR', 'RGBA', 'GRAY'), None for the others."""
    spec = ENCODINGS.get(encoding)
    if spec is None or spec.dtype != 'uint8':
        return None
    return 'GRAY' if spec.channels == 1 else spec.colour.upper() + ('A' if spec.channels == 4 else '')


def resize(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """Area-averaged resize to width × height (nothing done when the size already matches)."""
    if image.shape[1] == width and image.shape[0] == height:
        return image
    import cv2

    interpolation = cv2.INTER_AREA if width < image.shape[1] else cv2.INTER_LINEAR
    return cv2.resize(image, (width, height), interpolation=interpolation)
