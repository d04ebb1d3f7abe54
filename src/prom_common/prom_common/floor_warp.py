"""Warping an image by the robot's own motion through the ground plane (the camera model's homographies).

Floor pixels move exactly by the floor homography; pixels above the horizon by the homography of the plane at
infinity (rotation only). Things that stand up from the floor (walls, people) are only approximately right: their
parallax is not the floor's. Used by the predictor (the ego-warp baseline and the model's warped base frames) and by
the planner (a background that moves with the camera).
"""
from __future__ import annotations

import functools
import math

import cv2
import numpy as np

from prom_common.camera import CameraModel


def future_poses(velocities: np.ndarray, dt: float) -> np.ndarray:
    """(K, 2) (v, w) held over each step of `dt` → (K, 3) poses (x, y, yaw) after each step, in the frame of the
    start. Euler steps like the planner's rollout: the position advances along the yaw at the start of the step."""
    poses = np.zeros((len(velocities), 3))
    x = y = yaw = 0.0
    for k, (v, w) in enumerate(np.asarray(velocities, dtype=np.float64)):
        x, y, yaw = x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw), yaw + w * dt
        poses[k] = x, y, yaw
    return poses


@functools.lru_cache(maxsize=8)
def _pixel_grid(width: int, height: int) -> np.ndarray:
    """(3, H·W) homogeneous pixel centres, row by row, built once per image size (read-only)."""
    u, v = np.meshgrid(np.arange(width, dtype=np.float64), np.arange(height, dtype=np.float64))
    pixels = np.stack([u.ravel(), v.ravel(), np.ones(width * height)])
    pixels.setflags(write=False)
    return pixels


MAX_SIDE = 32767   # pixels: the most a side of an image cv2.remap (so `warp`) takes


def warp_maps(camera: CameraModel, move: tuple[float, float, float]) -> tuple[np.ndarray, np.ndarray]:
    """cv2.remap maps (H, W) float32 for the image after `move`: each pixel's source in the image before it."""
    H, W = camera.height, camera.width
    pixels = _pixel_grid(W, H)                                                             # (3, H·W) after
    floor = np.linalg.inv(camera.floor_homography(move)) @ pixels
    far = np.linalg.inv(camera.rotation_homography(move[2])) @ pixels
    below = (pixels[1] > camera.horizon_row())[None]
    with np.errstate(divide='ignore', invalid='ignore'):
        source = np.where(below & (floor[2] > 1e-9), floor / floor[2], far / far[2])
    source = np.nan_to_num(source, nan=-1.0, posinf=-1.0, neginf=-1.0)
    return source[0].reshape(H, W).astype(np.float32), source[1].reshape(H, W).astype(np.float32)


def warp(image: np.ndarray, camera: CameraModel, move: tuple[float, float, float], outside: float | None = None
         ) -> np.ndarray:
    """(H, W[, C]) image as the camera would see the static scene after `move`. What the image did not see: its
    edges replicated, or `outside` (NaN, for a float image, marks it unknown)."""
    map_u, map_v = warp_maps(camera, move)
    border = cv2.BORDER_REPLICATE if outside is None else cv2.BORDER_CONSTANT
    return cv2.remap(image, map_u, map_v, cv2.INTER_LINEAR, borderMode=border, borderValue=outside or 0.0)


def plan_velocities(controls: np.ndarray, model_dt: float, elapsed: float, frame_period: float, n_out: int
                    ) -> np.ndarray:
    """(n_out, 2) (v, w) on the way to each predicted frame from a plan's (K, 2) controls, each held for `model_dt`
    from the plan's start; the frames are `frame_period` apart from `elapsed` seconds after that start. Each frame gets
    the control at the middle of its interval (the last one held past the plan's end), as the training data gives
    the command averaged over the interval."""
    middle = elapsed + (np.arange(n_out) + 0.5) * frame_period
    index = np.clip(np.floor(middle / model_dt).astype(int), 0, len(controls) - 1)
    return np.asarray(controls, dtype=np.float32)[index]
