"""sensor_msgs/Image bytes ⇄ arrays: exact round trips, padded rows, and each kind of bad field named."""
from __future__ import annotations

import numpy as np
import pytest
from prom_common.image_encoding import ImageDecodeError, decode, encode, grey_image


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
