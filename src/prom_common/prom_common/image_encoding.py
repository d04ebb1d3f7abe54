"""sensor_msgs/Image encodings: the one table of what each holds, and decoding and encoding the message's bytes.

`decode` and `encode` are exact inverses, so a lossless source is published byte-exact. They take the message's
fields, not a message, so they import no ROS.
"""
from __future__ import annotations

import array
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


def message_data(image: np.ndarray) -> tuple[array.array, int]:
    """(data, step) of an image for a message built in rclpy: one copy into an array.array('B'), which rclpy keeps
    without its per-byte check. For a 1280×720 bgr8 frame that is 0.2 ms, against 7 ms for array.array('B', bytes)."""
    image = np.ascontiguousarray(image)
    data = array.array('B')
    data.frombytes(image.data.cast('B'))
    return data, int(image.strides[0]) if image.ndim > 1 else image.nbytes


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


# ---- sensor_msgs/CompressedImage, as image_transport's `compressed` plugin writes it ------------------------------
COMPRESSIONS = {'jpeg': '.jpg', 'png': '.png'}


def decode_compressed(format: str, data: bytes | bytearray | memoryview | np.ndarray) -> tuple[np.ndarray, str]:
    """CompressedImage fields → (image, encoding). OpenCV decodes the bytes (jpeg, png, anything it reads); the image
    comes back in the encoding recorded before the ';' of `format` ('rgb8; jpeg compressed bgr8') when that is only
    a channel order away, else as decoded: mono8, mono16, bgr8 or bgra8. ImageDecodeError('compressed', ...)."""
    import cv2

    if 'compresseddepth' in format.lower():
        raise ImageDecodeError('compressed', f"format '{format}': compressedDepth images are not supported "
                                             '(record or republish the depth topic raw)')
    buffer = np.frombuffer(data, dtype=np.uint8)
    if buffer.size == 0:
        raise ImageDecodeError('compressed', f"an empty CompressedImage (format '{format}')")
    image = cv2.imdecode(buffer, cv2.IMREAD_UNCHANGED)
    if image is None:
        raise ImageDecodeError('compressed', f"OpenCV cannot decode the {buffer.size} bytes of a CompressedImage "
                                             f"(format '{format}'): corrupt or not an image")
    channels = 1 if image.ndim == 2 else image.shape[2]
    encoding = {(1, 'uint8'): 'mono8', (1, 'uint16'): 'mono16', (3, 'uint8'): 'bgr8', (4, 'uint8'): 'bgra8'}.get(
        (channels, image.dtype.name))
    if encoding is None:
        raise ImageDecodeError('compressed', f"a CompressedImage (format '{format}') decodes to {channels}-channel "
                                             f'{image.dtype.name} pixels, which no 8-bit or mono16 encoding holds')
    recorded = format.split(';')[0].strip() if ';' in format else ''
    if recorded in ('rgb8', 'rgba8') and ENCODINGS[recorded].channels == channels:
        image = image[:, :, [2, 1, 0, 3][:channels]]
        encoding = recorded
    return np.ascontiguousarray(image), encoding


def encode_compressed(image: np.ndarray, encoding: str, compression: str = 'jpeg', quality: int = 95,
                      ) -> tuple[str, bytes]:
    """(format, data) of a CompressedImage, as image_transport's compressed publisher writes it: colour as bgr8
    (jpeg drops alpha), grey as is; format '<encoding>; <jpeg|png> compressed <what was compressed>'."""
    import cv2

    if compression not in COMPRESSIONS:
        raise ValueError(f"unknown compression '{compression}' (use one of {', '.join(COMPRESSIONS)})")
    spec = ENCODINGS.get(encoding)
    if spec is None or spec.dtype not in ('uint8', 'uint16') or (compression == 'jpeg' and spec.dtype != 'uint8'):
        raise ValueError(f"cannot {compression}-compress '{encoding}' images (8-bit images, or mono16 as png)")
    pixels, target = image, encoding
    if spec.channels > 1:
        keep = 4 if spec.channels == 4 and compression == 'png' else 3
        order = [2, 1, 0] if spec.colour == 'rgb' else [0, 1, 2]
        pixels = image[:, :, order + [3][:keep - 3]]
        target = 'bgra8' if keep == 4 else 'bgr8'
    flags = [cv2.IMWRITE_JPEG_QUALITY, int(quality)] if compression == 'jpeg' else []
    ok, buffer = cv2.imencode(COMPRESSIONS[compression], np.ascontiguousarray(pixels), flags)
    if not ok:
        raise ValueError(f"OpenCV cannot {compression}-compress a {image.shape} '{encoding}' image")
    return f'{encoding}; {compression} compressed {target}', buffer.tobytes()


def as_bgr8(image: np.ndarray, encoding: str) -> np.ndarray:
    """An image in any 8- or 16-bit integer encoding → (H, W) grey or (H, W, 3) BGR uint8 (16-bit: the high byte,
    as OpenCV reduces depth); ValueError for other encodings (floating point)."""
    spec = ENCODINGS.get(encoding)
    if spec is None or spec.dtype not in ('uint8', 'uint16'):
        raise ValueError(f"'{encoding}' images cannot be used as camera frames (8- or 16-bit integer encodings)")
    if spec.dtype == 'uint16':
        image = (image >> 8).astype(np.uint8)
    if spec.channels == 1:
        return image.reshape(image.shape[:2])
    return np.ascontiguousarray(image[:, :, [2, 1, 0]] if spec.colour == 'rgb' else image[:, :, :3])
