"""Ego-motion compensation by the ground plane: where the camera's own motion moves the static scene in the image.

The robot's planned velocities say where the camera will be at each predicted frame; the floor homography of the
camera model (prom_common.camera) says where each floor pixel of the last frame will then appear, and the homography
of the plane at infinity where each pixel above the horizon will. `EgoWarp` is the baseline built on it: the last
frame warped to each future pose, i.e. copy-last for a moving camera. Things that stand up from the floor (walls,
crossers) are only approximately right: their parallax is not the floor's.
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


def warp_maps(camera: CameraModel, move: tuple[float, float, float]) -> tuple[np.ndarray, np.ndarray]:
    """cv2.remap maps (H, W) float32 for the image after `move`: each pixel's source in the image before it."""
    H, W = camera.height, camera.width
    u, v = np.meshgrid(np.arange(W, dtype=np.float64), np.arange(H, dtype=np.float64))
    pixels = np.stack([u.ravel(), v.ravel(), np.ones(H * W)])                              # (3, H·W) after
    floor = np.linalg.inv(camera.floor_homography(move)) @ pixels
    far = np.linalg.inv(camera.rotation_homography(move[2])) @ pixels
    below = (pixels[1] > camera.horizon_row())[None]
    with np.errstate(divide='ignore', invalid='ignore'):
        source = np.where(below & (floor[2] > 1e-9), floor / floor[2], far / far[2])
    source = np.nan_to_num(source, nan=-1.0, posinf=-1.0, neginf=-1.0)
    return source[0].reshape(H, W).astype(np.float32), source[1].reshape(H, W).astype(np.float32)


def warp(image: np.ndarray, camera: CameraModel, move: tuple[float, float, float]) -> np.ndarray:
    """(H, W[, C]) image as the camera would see the static scene after `move` (edges replicated)."""
    map_u, map_v = warp_maps(camera, move)
    return cv2.remap(image, map_u, map_v, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)


class EgoWarp:
    """Copy-last for a moving camera: the last frame warped to the pose the robot's plan puts the camera at for each
    predicted frame. `camera` at the frames' size; `frame_period` s between frames."""

    def __init__(self, camera: CameraModel, frame_period: float, n_out: int = 10, name: str = 'ego_warp') -> None:
        self.camera, self.frame_period, self.n_out, self.name = camera, frame_period, n_out, name

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None) -> np.ndarray:
        """(B, n_in, C, H, W) → (B, n_out, C, H, W); motion (B, n_in + n_out, 2), the last n_out the plan."""
        B, n_in, C, H, W = frames.shape
        camera = self.camera.scaled_to(W, H)
        out = np.repeat(frames[:, -1:], self.n_out, axis=1)
        if motion is None:
            return out
        for b in range(B):
            last = np.ascontiguousarray(frames[b, -1].transpose(1, 2, 0))                     # (H, W, C)
            for k, move in enumerate(future_poses(motion[b, n_in:n_in + self.n_out], self.frame_period)):
                out[b, k] = warp(last, camera, tuple(move)).reshape(H, W, C).transpose(2, 0, 1)
        return out
