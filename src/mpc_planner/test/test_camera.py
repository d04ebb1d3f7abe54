"""Floor points ↔ pixels: what the obstacle cost maps are built on."""
from __future__ import annotations

import numpy as np
import pytest
from mpc_planner.camera import CameraModel
from mpc_planner.errors import CameraModelError
from mpc_planner.synthetic import camera_64

FLOOR_POINTS = np.array([[0.8, 0.0], [1.5, 0.4], [3.0, -1.0], [0.6, -0.2]])


@pytest.mark.parametrize('pitch', [0.0, 0.3])
def test_floor_point_to_pixel_and_back_is_the_same_point(pitch):
    camera = CameraModel.from_camera_info([300.0, 0, 159.5, 0, 300.0, 119.5, 0, 0, 1], 320, 240,
                                          mount_height=0.3, pitch=pitch, x_offset=0.1)
    pixels = camera.floor_to_pixel(FLOOR_POINTS)
    assert np.isfinite(pixels).all()
    np.testing.assert_allclose(camera.pixel_to_floor(pixels), FLOOR_POINTS, atol=1e-9)


def test_round_trip_through_the_64x64_resize_of_the_camera_image():
    camera = camera_64()
    np.testing.assert_allclose(camera.pixel_to_floor(camera.floor_to_pixel(FLOOR_POINTS)), FLOOR_POINTS, atol=1e-9)


def test_scaled_intrinsics_put_a_point_where_the_resize_puts_its_pixel():
    full = CameraModel.from_camera_info([277.0, 0, 159.5, 0, 277.0, 119.5, 0, 0, 1], 320, 240,
                                        mount_height=0.3, pitch=0.0, x_offset=0.0)
    small = full.scaled_to(64, 64)
    u, v = full.floor_to_pixel(FLOOR_POINTS).T
    # cv2.resize maps pixel centres: small = (full + 0.5) * scale - 0.5
    expected = np.column_stack([(u + 0.5) * 64 / 320 - 0.5, (v + 0.5) * 64 / 240 - 0.5])
    np.testing.assert_allclose(small.floor_to_pixel(FLOOR_POINTS), expected, atol=1e-9)


def test_pixels_at_or_above_the_horizon_are_not_on_the_floor():
    camera = camera_64()
    above = camera.pixel_to_floor(np.array([[32.0, 0.0], [32.0, camera.K[1, 2]]]))
    assert np.isnan(above).all()


def test_a_point_ahead_and_to_the_left_appears_left_of_centre_and_below_the_horizon():
    camera = camera_64()
    u, v = camera.floor_to_pixel(np.array([[1.0, 0.3]]))[0]
    assert u < camera.K[0, 2] and v > camera.K[1, 2]


def test_uncalibrated_camera_info_is_refused_with_a_reason():
    with pytest.raises(CameraModelError, match='calibrated'):
        CameraModel.from_camera_info([0.0] * 9, 320, 240, mount_height=0.3, pitch=0.0, x_offset=0.0)
