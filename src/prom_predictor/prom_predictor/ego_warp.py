"""Ego-motion compensation for the predictor: where the camera's own motion moves the static scene in the image.

The robot's planned velocities say where the camera will be at each predicted frame; prom_common.floor_warp moves the
last frame there through the ground plane. `EgoWarp` is the baseline built on it: copy-last for a moving camera.
"""
from __future__ import annotations

import numpy as np
from prom_common.camera import CameraModel
from prom_common.floor_warp import future_poses, warp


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

