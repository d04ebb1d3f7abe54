"""The ground-plane ego warp: the last frame moved to where the robot's plan puts the camera."""
from __future__ import annotations

import numpy as np
from prom_common.camera import CameraModel
from prom_common.floor_warp import future_poses, warp
from prom_predictor.ego_warp import EgoWarp
from prom_testing.boxes import floor_under_pixels


def floor_view(camera: CameraModel, pose: tuple[float, float, float]) -> np.ndarray:
    """(H, W) float32 image of a smooth floor texture seen from a robot at `pose` (world frame); grey above the
    horizon."""
    H, W = camera.height, camera.width
    _, (wx, wy) = floor_under_pixels(camera, pose)
    image = 0.5 + 0.25 * np.sin(4.0 * wx) * np.cos(3.0 * wy)
    return np.where(np.isfinite(image), image, 0.5).reshape(H, W).astype(np.float32)


def test_future_poses_integrate_the_plan_like_the_planner() -> None:
    poses = future_poses(np.array([[1.0, 0.0], [1.0, np.pi / 2], [0.0, 0.0]]), 0.5)
    np.testing.assert_allclose(poses, [[0.5, 0.0, 0.0], [1.0, 0.0, np.pi / 4], [1.0, 0.0, np.pi / 4]], atol=1e-12)


def test_warp_shows_the_floor_as_the_moved_camera_sees_it() -> None:
    camera = CameraModel.from_fov(160, 120, 100.0, position=(0.0, 0.0, 0.3), pitch=0.14)
    move = (0.2, 0.0, 0.15)
    now, truth = floor_view(camera, (0.0, 0.0, 0.0)), floor_view(camera, move)
    floor_rows = slice(int(camera.horizon_row()) + 15, camera.height)   # near the horizon the texture aliases
    warped = warp(now, camera, move)
    error = np.abs(warped - truth)[floor_rows, 10:-10].mean()
    assert error < 0.1 * np.abs(now - truth)[floor_rows, 10:-10].mean(), 'the warp undoes most of the motion'


def test_ego_warp_is_copy_last_without_motion_and_moves_with_it() -> None:
    camera = CameraModel.from_fov(64, 64, 100.0, position=(0.0, 0.0, 0.3), pitch=0.14)
    frames = np.stack([floor_view(camera, (0.0, 0.0, 0.0))] * 3)[None, :, None]          # (1, 3, 1, 64, 64)
    predictor = EgoWarp(camera, frame_period=0.1, n_out=4)
    still = predictor.predict(frames, np.zeros((1, 7, 2), np.float32))
    np.testing.assert_allclose(still, np.repeat(frames[:, -1:], 4, axis=1), atol=1e-6)
    turning = predictor.predict(frames, np.tile(np.array([0.3, 0.5], np.float32), (1, 7, 1)))
    truth = floor_view(camera, tuple(future_poses(np.tile([0.3, 0.5], (4, 1)), 0.1)[-1]))
    rows = slice(int(camera.horizon_row()) + 8, 64)
    assert np.abs(turning[0, -1, 0] - truth)[rows].mean() < 0.5 * np.abs(frames[0, -1, 0] - truth)[rows].mean()


def test_driving_straight_leaves_the_sky_and_moves_the_floor_in_every_channel() -> None:
    """Above the horizon only turning moves the view (what is there is far away), so driving straight leaves those
    rows as they were, to the bit; below it the floor comes closer. A colour image warps as each of its channels."""
    camera = CameraModel.from_fov(96, 64, 100.0, position=(0.0, 0.0, 0.3), pitch=0.14)
    rng = np.random.default_rng(0)
    image = rng.random((64, 96, 3), dtype=np.float32)
    warped = warp(image, camera, (0.3, 0.0, 0.0))
    sky = slice(0, int(np.floor(camera.horizon_row())) + 1)          # rows at or above the horizon
    np.testing.assert_array_equal(warped[sky], image[sky])
    assert np.abs(warped[-10:] - image[-10:]).mean() > 0.1               # the floor rows did move
    for c in range(3):
        np.testing.assert_array_equal(warped[..., c], warp(image[..., c].copy(), camera, (0.3, 0.0, 0.0)))


def test_a_turn_that_puts_a_direction_square_to_the_old_view_in_sight_leaves_no_nan() -> None:
    """Turned so far that the last column looks square to the view before: its source lies at infinity (given such a
    homography, cv2.warpPerspective returned NaN and, here, crashed the process). Edges replicated, every pixel is a
    value of the image; with `outside`, that column is unknown."""
    camera = CameraModel.from_fov(64, 64, 100.0, position=(0.0, 0.0, 0.3), pitch=0.0)
    square = np.pi / 2 - np.arctan((63 - camera.cx) / camera.fx)    # column 63 then looks 90° off the old axis
    image = np.random.default_rng(0).random((64, 64), dtype=np.float32) + 1.0
    for yaw in (square, -square):
        warped = warp(image, camera, (0.0, 0.0, yaw))
        assert np.isfinite(warped).all() and warped.min() >= image.min() and warped.max() <= image.max()
        unknown = np.isnan(warp(image, camera, (0.0, 0.0, yaw), outside=np.nan))
        assert unknown[:30, 63].all() or unknown[:30, 0].all()          # the sky of the column square to it
