"""The shared pinhole camera: floor points ↔ pixels (what the planner's cost maps are built on), the resize of its
intrinsics, and world points seen from a moving robot (what the simulator's ground truth is projected through)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from prom_common.camera import CameraModel
from prom_common.errors import CameraModelError

FLOOR_POINTS = np.array([[0.8, 0.0], [1.5, 0.4], [3.0, -1.0], [0.6, -0.2]])
K_32 = (100.0, 0.0, 16.0, 0.0, 90.0, 12.0, 0.0, 0.0, 1.0)


def camera_64() -> CameraModel:
    """A 320 × 240 camera 0.3 m up, seen through its 64 × 64 resize."""
    f = 160.0 / np.tan(0.6)
    k = (f, 0.0, 159.5, 0.0, f, 119.5, 0.0, 0.0, 1.0)
    return CameraModel(320, 240, k, position=(0.0, 0.0, 0.3)).scaled_to(64, 64)


@pytest.mark.parametrize('pitch', [0.0, 0.3])
def test_floor_point_to_pixel_and_back_is_the_same_point(pitch):
    camera = CameraModel.from_camera_info([300.0, 0, 159.5, 0, 300.0, 119.5, 0, 0, 1], 320, 240,
                                          position=(0.1, 0.0, 0.3), pitch=pitch)
    pixels = camera.floor_to_pixel(FLOOR_POINTS)
    assert np.isfinite(pixels).all()
    np.testing.assert_allclose(camera.pixel_to_floor(pixels), FLOOR_POINTS, atol=1e-9)


def test_round_trip_through_the_64x64_resize_of_the_camera_image():
    camera = camera_64()
    np.testing.assert_allclose(camera.pixel_to_floor(camera.floor_to_pixel(FLOOR_POINTS)), FLOOR_POINTS, atol=1e-9)


def test_scaled_intrinsics_put_a_point_where_the_resize_puts_its_pixel():
    full = CameraModel.from_camera_info([277.0, 0, 159.5, 0, 277.0, 119.5, 0, 0, 1], 320, 240,
                                        position=(0.0, 0.0, 0.3))
    small = full.scaled_to(64, 64)
    u, v = full.floor_to_pixel(FLOOR_POINTS).T
    # cv2.resize maps pixel centres: small = (full + 0.5) * scale - 0.5
    expected = np.column_stack([(u + 0.5) * 64 / 320 - 0.5, (v + 0.5) * 64 / 240 - 0.5])
    np.testing.assert_allclose(small.floor_to_pixel(FLOOR_POINTS), expected, atol=1e-9)


def test_pixels_at_or_above_the_horizon_are_not_on_the_floor():
    camera = camera_64()
    above = camera.pixel_to_floor(np.array([[32.0, 0.0], [32.0, camera.cy]]))
    assert np.isnan(above).all()


def test_a_point_ahead_and_to_the_left_appears_left_of_centre_and_below_the_horizon():
    camera = camera_64()
    u, v = camera.floor_to_pixel(np.array([[1.0, 0.3]]))[0]
    assert u < camera.cx and v > camera.cy


def test_uncalibrated_camera_info_is_refused_with_a_reason():
    with pytest.raises(CameraModelError, match='calibrated'):
        CameraModel.from_camera_info([0.0] * 9, 320, 240, position=(0.0, 0.0, 0.3))
    good = [300.0, 0, 159.5, 0, 300.0, 119.5, 0, 0, 1]
    for bad in ([math.nan, *good[1:]], [*good[:2], math.inf, *good[3:]], [*good[:8], 0.0], [*good[:6], 1.0, 0, 1],
                [2.0, 1.0, 0.0, 4.0, 2.0, 0.0, 0, 0, 1]):   # the last: fx, fy > 0 and singular
        with pytest.raises(CameraModelError, match='last row 0 0 1'):   # no inverse: the floor warp would raise
            CameraModel.from_camera_info(bad, 320, 240)


def test_resized_intrinsics_follow_cv2_resize():
    camera = CameraModel(32, 24, K_32)
    half = camera.scaled_to(16, 12)
    assert half.K == (50.0, 0.0, 7.75, 0.0, 45.0, 5.75, 0.0, 0.0, 1.0) and half.calibrated
    assert camera.scaled_to(32, 24) is camera
    assert not CameraModel(4, 4).calibrated and not CameraModel(4, 4).scaled_to(2, 2).calibrated


@pytest.mark.parametrize('width, height', [(16, 12), (64, 48), (40, 18)])
def test_the_scaled_principal_point_sits_where_the_resized_image_shows_the_original_one(width, height):
    """Resize images whose pixels hold their own column / row (in the original): at the new cx, cy they must read the
    original cx, cy, whatever resize does (area averaging down, bilinear up)."""
    import cv2

    def resize(image: np.ndarray) -> np.ndarray:
        interpolation = cv2.INTER_AREA if width < image.shape[1] else cv2.INTER_LINEAR
        return cv2.resize(image, (width, height), interpolation=interpolation)

    scaled = CameraModel(32, 24, K_32).scaled_to(width, height)
    columns = resize(np.tile(np.arange(32, dtype=np.float32), (24, 1)))[height // 2]
    rows = resize(np.tile(np.arange(24, dtype=np.float32)[:, None], (1, 32)))[:, width // 2]
    assert np.interp(scaled.cx, np.arange(width), columns) == pytest.approx(16.0, abs=1e-4)
    assert np.interp(scaled.cy, np.arange(height), rows) == pytest.approx(12.0, abs=1e-4)


def test_optical_axis_projects_to_the_principal_point_and_left_is_left():
    cam = CameraModel.from_fov(320, 240, 100.0, position=(0.0, 0.0, 0.3))
    u, v = cam.project(np.array([[3.0, 0.0, 0.3]]))[0]
    assert (u, v) == pytest.approx((cam.cx, cam.cy))
    assert cam.project(np.array([[3.0, 1.0, 0.3]]))[0, 0] < cam.cx   # +y (left of the robot) is on the image's left
    assert np.isnan(cam.project(np.array([[-1.0, 0.0, 0.3]]))).all()  # behind the camera
    assert np.isnan(cam.project(np.array([[1.0, 5.0, 0.3]]))).all()   # outside the image


def test_a_world_point_seen_from_a_moved_robot_is_where_the_robot_frame_puts_it():
    cam = CameraModel.from_fov(160, 120, 90.0, position=(0.1, 0.0, 0.3), pitch=0.1)
    pose = (1.0, -0.5, 0.7)
    local = np.array([[2.0, 0.3, 0.2]])
    c, s = np.cos(pose[2]), np.sin(pose[2])
    world = np.array([[pose[0] + c * 2.0 - s * 0.3, pose[1] + s * 2.0 + c * 0.3, 0.2]])
    np.testing.assert_allclose(cam.project(world, pose), cam.point_to_pixel(local), atol=1e-9)


def test_field_of_view_round_trips_through_the_intrinsics():
    cam = CameraModel.from_fov(320, 240, 100.0)
    assert cam.hfov_deg == pytest.approx(100.0) and cam.fx == cam.fy and cam.cx == 159.5
    assert cam.projection() == (cam.fx, 0.0, 159.5, 0.0, 0.0, cam.fy, 119.5, 0.0, 0.0, 0.0, 1.0, 0.0)


def _moved(points: np.ndarray, move: tuple[float, float, float]) -> np.ndarray:
    """Floor or 3-D points (base frame now) in the base frame after the robot moves by `move`."""
    x, y, yaw = move
    c, s = np.cos(yaw), np.sin(yaw)
    dx, dy = points[:, 0] - x, points[:, 1] - y
    return np.column_stack([c * dx + s * dy, -s * dx + c * dy, *points[:, 2:].T])


def test_floor_homography_moves_floor_pixels_where_the_moved_camera_sees_them() -> None:
    camera = CameraModel.from_fov(320, 240, 100.0, position=(0.05, 0.0, 0.3), pitch=0.14)
    floor = np.array([[1.0, 0.2], [2.0, -0.5], [0.8, 0.0], [5.0, 1.0]])
    for move in ((0.1, 0.0, 0.0), (0.1, 0.02, 0.1), (0.0, 0.0, -0.3), (0.3, -0.1, 0.4)):
        now, after = camera.floor_to_pixel(floor), camera.floor_to_pixel(_moved(floor, move))
        mapped = camera.floor_homography(move) @ np.column_stack([now, np.ones(len(now))]).T
        np.testing.assert_allclose((mapped[:2] / mapped[2]).T, after, atol=1e-9)


def test_rotation_homography_moves_distant_points_and_the_horizon_divides_floor_from_sky() -> None:
    camera = CameraModel.from_fov(320, 240, 100.0, position=(0.0, 0.0, 0.3), pitch=0.14)
    far = np.array([[1e6 * np.cos(a), 1e6 * np.sin(a), 0.3] for a in (0.0, 0.3, -0.4)])
    now, after = camera.point_to_pixel(far), camera.point_to_pixel(_moved(far, (0.0, 0.0, 0.3)))
    mapped = camera.rotation_homography(0.3) @ np.column_stack([now, np.ones(3)]).T
    np.testing.assert_allclose((mapped[:2] / mapped[2]).T, after, atol=1e-6)
    horizon = camera.horizon_row()
    assert np.isfinite(camera.pixel_to_floor(np.array([[160.0, horizon + 1.0]]))).all()
    assert np.isnan(camera.pixel_to_floor(np.array([[160.0, horizon - 1.0]]))).all()


def test_height_above_a_floor_point_is_the_height_of_the_upright_point_its_pixel_sees() -> None:
    camera = CameraModel.from_fov(320, 240, 100.0, position=(0.05, 0.1, 0.3), pitch=0.14)
    floor = np.array([[1.0, 0.2], [2.0, -0.5], [3.0, 1.0]])
    for height in (0.0, 0.05, 0.32, 0.6):   # below, at and above the camera
        tops = camera.point_to_pixel(np.column_stack([floor, np.full(len(floor), height)]))
        np.testing.assert_allclose(camera.height_above(tops, floor), height, atol=1e-9)
