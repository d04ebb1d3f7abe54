"""sensor_msgs/Image encodings: the one table of what each holds, and decoding and encoding the message's bytes.

`decode` and `encode` are exact inverses, so a lossless source is published byte-exact. They take the message's
fields, not a message, so they import no ROS.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Encoding:
    dtype: str      # numpy dtype of one channel
    channels: int
    colour: str     # order of the colour channels ('rgb', 'bgr'; alpha after them), '' for grey


ENCODINGS: dict[str, Encoding] = {
    'mono8': Encoding('uint8', 1, ''), 'mono16': Encoding('uint16', 1, ''), '8UC1': Encoding('uint8', 1, ''),
    '16UC1': Encoding('uint16', 1, ''), '32FC1': Encoding('float32', 1, ''),
    'bgr8': Encoding('uint8', 3, 'bgr'), 'rgb8': Encoding('uint8', 3, 'rgb'), '8UC3': Encoding('uint8', 3, 'bgr'),
    'bgra8': Encoding('uint8', 4, 'bgr'), 'rgba8': Encoding('uint8', 4, 'rgb'),
}
# ITU-R 601 luma (OpenCV's RGB2GRAY weights)
LUMA = {'rgb': (0.299, 0.587, 0.114), 'bgr': (0.114, 0.587, 0.299)}


class ImageDecodeError(ValueError):
    """Image fields that do not make an image; `kind` says which check failed: encoding, size or step."""

    def __init__(self, kind: str, message: str) -> None:
        super().__init__(message)
        self.kind = kind


def channels_of(encoding: str) -> int:
    return ENCODINGS[encoding].channels if encoding in ENCODINGS else 1


def decode(data: bytes | bytearray | memoryview | np.ndarray, width: int, height: int, step: int, encoding: str,
           is_bigendian: bool = False, *, exact: bool = False) -> np.ndarray:
    """sensor_msgs/Image fields → an (H, W) or (H, W, C) array in the encoding's dtype, native byte order; rows
    padded to `step` are cropped. `exact`: the data must be step × height bytes, not just at least that."""
    if encoding not in ENCODINGS:
        raise ImageDecodeError('encoding', f"encoding '{encoding}' is not supported (known: {', '.join(ENCODINGS)})")
    spec = ENCODINGS[encoding]
    dtype = np.dtype(spec.dtype).newbyteorder('>' if is_bigendian else '<')
    row = width * spec.channels * dtype.itemsize
    buffer = np.frombuffer(data, dtype=np.uint8)
    if height <= 0 or width <= 0:
        raise ImageDecodeError('size', f'image of {width}×{height} pixels')
    if step < row:
        raise ImageDecodeError('step', f'step {step} is shorter than a row of {width} {encoding} pixels ({row} bytes)')
    if buffer.size < step * height or (exact and buffer.size != step * height):
        raise ImageDecodeError('size', f'image data of {buffer.size} bytes does not hold {height} rows of step {step} '
                                       f'({width}×{height} {encoding})')
    rows = buffer[:step * height].reshape(height, step)[:, :row]
    image = np.ascontiguousarray(rows).view(dtype).astype(dtype.newbyteorder('='), copy=False)
    return image.reshape((height, width) if spec.channels == 1 else (height, width, spec.channels))


def encode(image: np.ndarray) -> tuple[bytes, int]:
    """(data, step) of an image as sensor_msgs/Image stores it: rows packed, in the byte order numpy holds them."""
    image = np.ascontiguousarray(image)
    return image.tobytes(), int(image.strides[0])


def grey_image(msg: Any) -> np.ndarray:
    """A sensor_msgs/Image (duck-typed; 8-bit encodings) → (H, W) uint8 grey. ValueError saying what is wrong."""
    encoding = str(msg.encoding)
    if encoding not in ENCODINGS or ENCODINGS[encoding].dtype != 'uint8':
        eight_bit = [name for name, spec in ENCODINGS.items() if spec.dtype == 'uint8']
        raise ValueError(f"encoding '{encoding}' is not supported (use one of {', '.join(eight_bit)})")
    pixels = decode(msg.data, int(msg.width), int(msg.height), int(msg.step), encoding)
    if pixels.ndim == 2:
        return pixels
    spec = ENCODINGS[encoding]
    weights = LUMA[spec.colour] + (0.0,) * (spec.channels - 3)
    grey = pixels.astype(np.float32) @ np.asarray(weights, dtype=np.float32)
    return np.clip(grey + 0.5, 0, 255).astype(np.uint8)
