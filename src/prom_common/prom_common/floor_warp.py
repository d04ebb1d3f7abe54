"""Warping an image by the robot's own motion through the ground plane (the camera model's homographies).

Floor pixels move exactly by the floor homography; pixels above the horizon by the homography of the plane at
infinity (rotation only). Things that stand up from the floor (walls, people) are only approximately right: their
parallax is not the floor's. Used by the predictor (the ego-warp baseline and the model's warped base frames) and by
the planner (a background that moves with the camera).
"""
from __future__ import annotations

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


MAX_SIDE = 32767   # pixels: cv2's warps (so `warp`) address source pixels in 16 bits; larger images come out wrong


FAR_OFF = 65536.0   # pixels: cv2.warpPerspective's fixed point returns NaN, or crashes, for sources this far off


def warp(image: np.ndarray, camera: CameraModel, move: tuple[float, float, float], outside: float | None = None
         ) -> np.ndarray:
    """(H, W[, C]) image as the camera would see the static scene after `move`. What the image did not see: its
    edges replicated, or `outside` (NaN, for a float image, marks it unknown). Two perspective warps (the floor's
    homography below the horizon, the rotation's above it and where the floor point seen now was behind the camera
    before), blended by that mask."""
    x, y, yaw = move
    c, s = math.cos(yaw), math.sin(yaw)
    back = (-(c * x + s * y), s * x - c * y, -yaw)                           # where the robot was, seen after `move`
    floor = camera.floor_homography(back)                                    # pixels after → before, on the floor
    far = camera.rotation_homography(-yaw)                                   # ... at infinity
    u, v = np.arange(camera.width, dtype=np.float64), np.arange(camera.height, dtype=np.float64)[:, None]
    floor_w = _row(floor, 2, u, v)                                           # the floor point's depth before
    on_floor = (v > camera.horizon_row()) & (floor_w > 1e-9)                 # (H, W)
    below = _perspective(image, floor, floor_w, u, v, outside)               # (H, W[, C]), a C of 1 dropped
    above = _perspective(image, far, _row(far, 2, u, v), u, v, outside)
    return np.where(on_floor if below.ndim == 2 else on_floor[..., None], below, above)


def _row(h: np.ndarray, i: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(H, W): row i of homography `h` applied to every pixel (u, v, 1) of the grid of columns `u` (W,) and rows
    `v` (H, 1)."""
    return h[i, 0] * u + h[i, 1] * v + h[i, 2]


def _perspective(image: np.ndarray, h: np.ndarray, w: np.ndarray, u: np.ndarray, v: np.ndarray,
                 outside: float | None) -> np.ndarray:
    """`image` warped by `h` (pixels after → before; `w` its third row on the grid, `_row(h, 2, u, v)`) onto the
    grid: OpenCV's warpPerspective, unless `h` sends some pixel FAR_OFF or more off the image (a direction nearly
    square to the view before, in sight): then cv2.remap of the source coordinates, each clipped to a pixel beyond
    the image's edge."""
    size = (len(u), len(v))
    border = cv2.BORDER_REPLICATE if outside is None else cv2.BORDER_CONSTANT
    value = 0.0 if outside is None else outside
    reach = max(_row(np.abs(h), i, u[-1], v[-1, 0]) for i in (0, 1))       # a bound on |numerator|
    if np.abs(w).min() * FAR_OFF > reach:
        return cv2.warpPerspective(image, h, size, flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP, borderMode=border,
                                   borderValue=value)
    with np.errstate(divide='ignore', invalid='ignore'):
        maps = [np.nan_to_num(_row(h, i, u, v) / w, nan=-1.0).clip(-1.0, n).astype(np.float32)
                for i, n in ((0, size[0]), (1, size[1]))]
    return cv2.remap(image, maps[0], maps[1], cv2.INTER_LINEAR, borderMode=border, borderValue=value)


def plan_velocities(controls: np.ndarray, model_dt: float, elapsed: float, frame_period: float, n_out: int
                    ) -> np.ndarray:
    """(n_out, 2) (v, w) on the way to each predicted frame from a plan's (K, 2) controls, each held for `model_dt`
    from the plan's start; the frames are `frame_period` apart from `elapsed` seconds after that start. Each frame gets
    the control at the middle of its interval (the last one held past the plan's end), as the training data gives
    the command averaged over the interval."""
    middle = elapsed + (np.arange(n_out) + 0.5) * frame_period
    index = np.clip(np.floor(middle / model_dt).astype(int), 0, len(controls) - 1)
    return np.asarray(controls, dtype=np.float32)[index]
