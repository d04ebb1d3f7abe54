from __future__ import annotations

import numpy as np
import pytest
from camera_replay.frames import CameraModel, convert_encoding, data_bytes, image_from_bytes, resize


@pytest.mark.parametrize(('encoding', 'shape', 'dtype'), [('mono8', (3, 5), np.uint8), ('bgr8', (3, 5, 3), np.uint8),
                                                          ('mono16', (3, 5), np.uint16),
                                                          ('32FC1', (3, 5), np.float32)])
def test_image_bytes_round_trip_exactly(encoding, shape, dtype):
    image = (np.arange(np.prod(shape)) * 7).astype(dtype).reshape(shape)
    data, step = data_bytes(image)
    assert np.array_equal(image_from_bytes(data, 5, 3, step, encoding), image)


def test_padded_rows_are_cropped():
    image = np.arange(12, dtype=np.uint8).reshape(3, 4)
    padded = np.zeros((3, 8), np.uint8)
    padded[:, :4] = image
    assert np.array_equal(image_from_bytes(padded.tobytes(), 4, 3, 8, 'mono8'), image)


def test_image_data_shorter_than_its_header_says_is_rejected():
    with pytest.raises(ValueError, match='does not hold'):
        image_from_bytes(b'\x00' * 10, 4, 3, 4, 'mono8')


def test_grayscale_conversion_and_passthrough():
    bgr = np.zeros((2, 2, 3), np.uint8)
    bgr[..., 2] = 255           # red
    mono, encoding = convert_encoding(bgr, 'bgr8', 'mono8')
    assert encoding == 'mono8' and mono.shape == (2, 2) and mono[0, 0] == 76     # 0.299 * 255
    assert convert_encoding(bgr, 'bgr8', 'passthrough')[0] is bgr
    rgb, _ = convert_encoding(bgr, 'bgr8', 'rgb8')
    assert rgb[0, 0].tolist() == [255, 0, 0]
    with pytest.raises(ValueError, match='cannot convert'):
        convert_encoding(np.zeros((2, 2), np.uint16), 'mono16', 'mono8')


def test_resize_and_scaled_intrinsics():
    assert resize(np.zeros((24, 32, 3), np.uint8), 16, 12).shape == (12, 16, 3)
    camera = CameraModel(32, 24, (100.0, 0.0, 16.0, 0.0, 90.0, 12.0, 0.0, 0.0, 1.0))
    half = camera.scaled(16, 12)
    assert half.K == (50.0, 0.0, 7.75, 0.0, 45.0, 5.75, 0.0, 0.0, 1.0) and half.calibrated
    assert not CameraModel(4, 4).calibrated and not CameraModel(4, 4).scaled(2, 2).calibrated


@pytest.mark.parametrize('width, height', [(16, 12), (64, 48), (40, 18)])
def test_the_scaled_principal_point_sits_where_the_resized_image_shows_the_original_one(width, height):
    """Resize images whose pixels hold their own column / row (in the original): at the new cx, cy they must read the
    original cx, cy, whatever resize does (area averaging down, bilinear up)."""
    camera = CameraModel(32, 24, (100.0, 0.0, 16.0, 0.0, 90.0, 12.0, 0.0, 0.0, 1.0))
    scaled = camera.scaled(width, height)
    columns = resize(np.tile(np.arange(32, dtype=np.float32), (24, 1)), width, height)[height // 2]
    rows = resize(np.tile(np.arange(24, dtype=np.float32)[:, None], (1, 32)), width, height)[:, width // 2]
    assert np.interp(scaled.K[2], np.arange(width), columns) == pytest.approx(16.0, abs=1e-4)
    assert np.interp(scaled.K[5], np.arange(height), rows) == pytest.approx(12.0, abs=1e-4)
