"""Frames as numpy arrays with their ROS encoding, the camera model, and the conversions between them.

A frame's `image` is (H, W) for single-channel encodings and (H, W, C) otherwise, in the dtype the encoding names;
`data_bytes`/`image_from_bytes` are the exact inverse of each other, so a lossless source is published byte-exact.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# encoding -> (numpy dtype, channels), for the sensor_msgs/image_encodings the replay can carry
ENCODINGS: dict[str, tuple[str, int]] = {
    'mono8': ('uint8', 1), 'mono16': ('uint16', 1), 'bgr8': ('uint8', 3), 'rgb8': ('uint8', 3),
    'bgra8': ('uint8', 4), 'rgba8': ('uint8', 4), '8UC1': ('uint8', 1), '8UC3': ('uint8', 3),
    '16UC1': ('uint16', 1), '32FC1': ('float32', 1),
}
OUTPUT_ENCODINGS = ('passthrough', 'mono8', 'bgr8', 'rgb8')


@dataclass(frozen=True)
class CameraModel:
    """What sensor_msgs/CameraInfo carries; `K` all zeros means uncalibrated (as CameraInfo.msg defines it)."""

    width: int
    height: int
    K: tuple[float, ...] = (0.0,) * 9           # 3×3 row-major
    D: tuple[float, ...] = ()
    distortion_model: str = 'plumb_bob'
    frame_id: str = ''

    @property
    def calibrated(self) -> bool:
        return any(self.K)

    def scaled(self, width: int, height: int) -> CameraModel:
        """The same camera after resizing its images to width × height, as cv2.resize maps pixels: focal lengths (and
        skew) scale, the principal point maps pixel centre to pixel centre, c' = (c + 0.5)·s − 0.5."""
        sx, sy = width / self.width, height / self.height
        k = list(self.K)
        if self.calibrated:
            k[0], k[1], k[2] = k[0] * sx, k[1] * sx, (k[2] + 0.5) * sx - 0.5
            k[4], k[5] = k[4] * sy, (k[5] + 0.5) * sy - 0.5
        return CameraModel(width, height, tuple(k), self.D, self.distortion_model, self.frame_id)

    def projection(self) -> tuple[float, ...]:
        """P = [K | 0] (3×4 row-major), what a monocular camera without rectification reports."""
        k = self.K
        return (k[0], k[1], k[2], 0.0, k[3], k[4], k[5], 0.0, k[6], k[7], k[8], 0.0)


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

    @property
    def height(self) -> int:
        return int(self.image.shape[0])

    @property
    def width(self) -> int:
        return int(self.image.shape[1])


def channels_of(encoding: str) -> int:
    return ENCODINGS[encoding][1] if encoding in ENCODINGS else 1


def data_bytes(image: np.ndarray) -> tuple[bytes, int]:
    """(data, step) of an image as sensor_msgs/Image stores it: rows packed, little-endian as numpy holds them."""
    image = np.ascontiguousarray(image)
    return image.tobytes(), int(image.strides[0])


def image_from_bytes(data: bytes | bytearray | memoryview | np.ndarray, width: int, height: int, step: int,
                     encoding: str, is_bigendian: bool = False) -> np.ndarray:
    """sensor_msgs/Image fields → an (H, W[, C]) array; rows padded to `step` are cropped. ValueError if they lie."""
    if encoding not in ENCODINGS:
        raise ValueError(f"encoding '{encoding}' is not supported (known: {', '.join(ENCODINGS)})")
    dtype_name, channels = ENCODINGS[encoding]
    dtype = np.dtype(dtype_name).newbyteorder('>' if is_bigendian else '<')
    row = width * channels * dtype.itemsize
    buffer = np.frombuffer(data, dtype=np.uint8)
    if step < row or buffer.size < step * height:
        raise ValueError(f'image data of {buffer.size} bytes does not hold {height} rows of step {step} '
                         f'({width}×{height} {encoding})')
    rows = buffer[:step * height].reshape(height, step)[:, :row]
    image = np.ascontiguousarray(rows).view(dtype).astype(dtype.newbyteorder('='), copy=False)
    return image.reshape((height, width) if channels == 1 else (height, width, channels))


def convert_encoding(image: np.ndarray, encoding: str, target: str) -> tuple[np.ndarray, str]:
    """Convert to `target` ('passthrough' keeps the image as it is). ValueError for a conversion that makes no sense."""
    if target in ('passthrough', encoding):
        return image, encoding
    import cv2

    colour_in = {'bgr8': 'BGR', 'rgb8': 'RGB', 'bgra8': 'BGRA', 'rgba8': 'RGBA', 'mono8': 'GRAY', '8UC1': 'GRAY',
                 '8UC3': 'BGR'}.get(encoding)
    colour_out = {'bgr8': 'BGR', 'rgb8': 'RGB', 'mono8': 'GRAY'}.get(target)
    if colour_in is None or colour_out is None:
        raise ValueError(f"cannot convert '{encoding}' images to '{target}' (8-bit colour or mono8 sources only)")
    if colour_in == colour_out:
        return image, target
    code = getattr(cv2, f'COLOR_{colour_in}2{colour_out}')
    return cv2.cvtColor(image, code), target


def resize(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """Area-averaged resize to width × height (nothing done when the size already matches)."""
    if image.shape[1] == width and image.shape[0] == height:
        return image
    import cv2

    interpolation = cv2.INTER_AREA if width < image.shape[1] else cv2.INTER_LINEAR
    return cv2.resize(image, (width, height), interpolation=interpolation)
