"""sensor_msgs/Image bytes ⇄ arrays: exact round trips, padded rows, and each kind of bad field named."""
from __future__ import annotations

import numpy as np
import pytest
from prom_common.image_encoding import (
    ImageDecodeError,
    as_bgr8,
    decode,
    decode_compressed,
    encode,
    encode_compressed,
    grey_image,
)


@pytest.mark.parametrize(('encoding', 'shape', 'dtype'), [('mono8', (3, 5), np.uint8), ('bgr8', (3, 5, 3), np.uint8),
                                                          ('mono16', (3, 5), np.uint16),
                                                          ('32FC1', (3, 5), np.float32)])
def test_image_bytes_round_trip_exactly(encoding, shape, dtype):
    image = (np.arange(np.prod(shape)) * 7).astype(dtype).reshape(shape)
    data, step = encode(image)
    assert np.array_equal(decode(data, 5, 3, step, encoding), image)


def test_padded_rows_are_cropped():
    image = np.arange(12, dtype=np.uint8).reshape(3, 4)
    padded = np.zeros((3, 8), np.uint8)
    padded[:, :4] = image
    assert np.array_equal(decode(padded.tobytes(), 4, 3, 8, 'mono8'), image)


def test_image_data_shorter_than_its_header_says_is_rejected():
    with pytest.raises(ValueError, match='does not hold'):
        decode(b'\x00' * 10, 4, 3, 4, 'mono8')


def test_each_bad_field_is_named_by_its_kind():
    for kind, args in [('encoding', (b'', 1, 1, 1, 'yuv422')), ('size', (b'', 0, 1, 1, 'mono8')),
                       ('step', (b'\x00' * 8, 4, 2, 3, 'mono8'))]:
        with pytest.raises(ImageDecodeError) as e:
            decode(*args)
        assert e.value.kind == kind
    with pytest.raises(ImageDecodeError, match='does not hold'):   # exact: one byte too many is refused too
        decode(b'\x00' * 13, 4, 3, 4, 'mono8', exact=True)


class _Image:
    def __init__(self, encoding: str, pixels: np.ndarray) -> None:
        self.encoding, self.height, self.width = encoding, pixels.shape[0], pixels.shape[1]
        self.data, self.step = encode(pixels)


def test_grey_image_weighs_colour_channels_in_their_order_and_refuses_16_bit():
    rgb = np.zeros((2, 2, 3), np.uint8)
    rgb[..., 0] = 255   # red
    assert grey_image(_Image('rgb8', rgb))[0, 0] == 76              # 0.299 * 255
    assert grey_image(_Image('bgr8', rgb))[0, 0] == 29              # 0.114 * 255: channel 0 is blue in bgr8
    assert grey_image(_Image('mono8', rgb[..., 0]))[0, 0] == 255
    with pytest.raises(ValueError, match='not supported'):
        grey_image(_Image('mono16', np.zeros((2, 2), np.uint16)))


# ---- CompressedImage ------------------------------------------------------------------------------------------------

def _picture(channels: int, dtype=np.uint8) -> np.ndarray:
    """A smooth image (jpeg keeps it within a few levels), distinct per channel."""
    yy, xx = np.mgrid[0:24, 0:32]
    planes = [(40 + 3 * xx + 2 * yy + 50 * c) % 256 for c in range(channels)]
    image = np.stack(planes, axis=-1) if channels > 1 else planes[0]
    return (image * (257 if dtype == np.uint16 else 1)).astype(dtype)


@pytest.mark.parametrize(('encoding', 'channels', 'dtype'), [('mono8', 1, np.uint8), ('bgr8', 3, np.uint8),
                                                             ('rgb8', 3, np.uint8), ('bgra8', 4, np.uint8),
                                                             ('mono16', 1, np.uint16)])
def test_png_compressed_images_come_back_exactly_in_their_recorded_encoding(encoding, channels, dtype):
    image = _picture(channels, dtype)
    fmt, data = encode_compressed(image, encoding, 'png')
    target = {'rgb8': 'bgr8'}.get(encoding, encoding)
    assert fmt == f'{encoding}; png compressed {target}'   # what image_transport's compressed publisher writes
    pixels, decoded = decode_compressed(fmt, data)
    assert decoded == encoding and pixels.dtype == dtype and np.array_equal(pixels, image)


@pytest.mark.parametrize(('encoding', 'channels'), [('mono8', 1), ('bgr8', 3), ('rgb8', 3)])
def test_jpeg_compressed_images_come_back_close_in_their_recorded_encoding(encoding, channels):
    image = _picture(channels)
    fmt, data = encode_compressed(image, encoding, 'jpeg')
    pixels, decoded = decode_compressed(fmt, data)
    assert decoded == encoding and pixels.shape == image.shape
    assert np.abs(pixels.astype(int) - image).mean() < 3


def test_a_bare_format_as_older_drivers_write_it_decodes_as_opencv_gives_it():
    _, data = encode_compressed(_picture(3), 'bgr8', 'jpeg')
    pixels, encoding = decode_compressed('jpeg', data)
    assert encoding == 'bgr8' and pixels.shape == (24, 32, 3)


@pytest.mark.parametrize(('fmt', 'data', 'says'), [('jpeg', b'', 'empty'), ('jpeg', b'\xff\xd8 not a jpeg', 'cannot'),
                                                   ('16UC1; compressedDepth png', b'\x00' * 20, 'compressedDepth')])
def test_a_bad_compressed_image_is_a_compressed_decode_error(fmt, data, says):
    with pytest.raises(ImageDecodeError, match=says) as caught:
        decode_compressed(fmt, data)
    assert caught.value.kind == 'compressed'


def test_training_frames_of_any_integer_encoding_become_bgr8():
    rgb = _picture(3)
    assert np.array_equal(as_bgr8(rgb, 'rgb8'), rgb[:, :, ::-1])
    assert np.array_equal(as_bgr8(_picture(1, np.uint16), 'mono16'), _picture(1))
    with pytest.raises(ValueError, match='32FC1'):
        as_bgr8(np.zeros((2, 2), np.float32), '32FC1')
