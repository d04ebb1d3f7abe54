"""Pinhole camera on the robot: floor points (robot frame) ↔ pixels.

Frames: the robot frame is REP-103 (x forward, y left, z up, origin on the floor under the robot centre); the optical
frame is REP-103's camera_optical (z forward, x right, y down). The camera sits at (x_offset, 0, height) and is
pitched down by `pitch` about the robot's y axis.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mpc_planner.errors import CameraModelError


@dataclass(frozen=True)
class CameraModel:
    K: np.ndarray    # (3, 3) intrinsics of an image of width × height pixels
    width: int
    height: int
    mount_height: float   # m
    pitch: float          # rad, positive looking down
    x_offset: float       # m

    @classmethod
    def from_camera_info(cls, k: list[float] | np.ndarray, width: int, height: int, *, mount_height: float,
                         pitch: float, x_offset: float) -> CameraModel:
        K = np.asarray(k, dtype=np.float64).reshape(3, 3)
        if width <= 0 or height <= 0 or K[0, 0] <= 0 or K[1, 1] <= 0:
            raise CameraModelError(f'camera_info has no usable intrinsics (width {width}, height {height}, '
                                   f'fx {K[0, 0]}, fy {K[1, 1]}): is the camera calibrated?')
        return cls(K, int(width), int(height), mount_height, pitch, x_offset)

    def scaled_to(self, width: int, height: int) -> CameraModel:
        """The same camera for the image resized to width × height (as cv2.resize maps pixel centres)."""
        if (width, height) == (self.width, self.height):
            return self
        sx, sy = width / self.width, height / self.height
        K = self.K.copy()
        K[0, 0] *= sx
        K[1, 1] *= sy
        K[0, 2] = (K[0, 2] + 0.5) * sx - 0.5
        K[1, 2] = (K[1, 2] + 0.5) * sy - 0.5
        return CameraModel(K, width, height, self.mount_height, self.pitch, self.x_offset)

    def _rotation(self) -> np.ndarray:
        """Optical-frame vectors → robot-frame vectors."""
        optical_to_body = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
        c, s = np.cos(self.pitch), np.sin(self.pitch)
        pitch_down = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])  # rotation about +y by +pitch
        return pitch_down @ optical_to_body

    def pixel_to_floor(self, uv: np.ndarray) -> np.ndarray:
        """(M, 2) pixels (u right, v down) → (M, 2) floor points (x, y) in the robot frame; NaN at or above the
        horizon."""
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        rays = np.linalg.solve(self.K, np.column_stack([uv, np.ones(len(uv))]).T)  # (3, M) optical
        rays = self._rotation() @ rays                                             # (3, M) robot
        with np.errstate(divide='ignore', invalid='ignore'):
            s = np.where(rays[2] < -1e-9, -self.mount_height / rays[2], np.nan)
        x = self.x_offset + s * rays[0]
        y = s * rays[1]
        return np.column_stack([x, y])

    def floor_to_pixel(self, xy: np.ndarray) -> np.ndarray:
        """(M, 2) floor points (robot frame) → (M, 2) pixels; NaN for points behind the camera."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        return self.point_to_pixel(np.column_stack([xy, np.zeros(len(xy))]))

    def point_to_pixel(self, xyz: np.ndarray) -> np.ndarray:
        """(M, 3) points in the robot frame → (M, 2) pixels; NaN for points behind the camera."""
        xyz = np.asarray(xyz, dtype=np.float64).reshape(-1, 3)
        p = xyz - np.array([self.x_offset, 0.0, self.mount_height])
        optical = self._rotation().T @ p.T   # (3, M)
        with np.errstate(divide='ignore', invalid='ignore'):
            z = np.where(optical[2] > 1e-9, optical[2], np.nan)
            uvw = self.K @ (optical / z)
        return uvw[:2].T

    def bearing_of_column(self, u: np.ndarray) -> np.ndarray:
        """Image columns → bearing in the robot frame (rad, left positive) of the vertical plane through them."""
        u = np.asarray(u, dtype=np.float64)
        return np.arctan2(-(u - self.K[0, 2]) / self.K[0, 0], 1.0)
