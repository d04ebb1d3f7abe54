"""The pinhole camera every package shares: what sensor_msgs/CameraInfo carries, and where it sits on the robot.

Frames (REP-103/105): the base frame is base_link (x forward, y left, z up, origin on the floor under the robot's
centre); the optical frame is camera_optical (z forward, x right, y down). The optical centre is at `position` in
the base frame, pitched down by `pitch` (rad) about the base's y axis. Pixels follow OpenCV: (u, v) = column, row,
with the centre of the top-left pixel at (0, 0). `K` all zeros means uncalibrated, as CameraInfo.msg defines it.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from prom_common.errors import CameraModelError
from prom_common.params import param

# The camera's mounting on the robot as the nodes that need it declare it (mpc_planner, prom_predictor), one list of
# defaults for both: prom_sim's camera (0.3 m high, pitched 8° down), which the shipped models were trained on.
MOUNTING = {
    'camera_height': (0.3, param('Camera optical centre above the floor (m)', min=0.01, max=10.0)),
    'camera_pitch': (0.1396, param('Camera pitch, positive looking down (rad)', min=-1.5, max=1.5)),
    'camera_x_offset': (0.0, param('Camera ahead of the robot centre (m)', min=-5.0, max=5.0)),
}


def mounting_field(name: str, purpose: str = '') -> Any:
    """The config dataclass field of the mounting parameter `name` (a key of MOUNTING), its description led by
    `purpose` (what the node uses it for)."""
    default, metadata = MOUNTING[name]
    spec = metadata['param']
    description = purpose + spec.description[0].lower() + spec.description[1:] if purpose else spec.description
    return field(default=default, metadata={'param': replace(spec, description=description)})


@dataclass(frozen=True)
class CameraModel:
    width: int
    height: int
    K: tuple[float, ...] = (0.0,) * 9                       # 3×3 row-major
    D: tuple[float, ...] = ()
    distortion_model: str = 'plumb_bob'
    frame_id: str = ''
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)  # optical centre in the base frame, m
    pitch: float = 0.0                                      # rad, positive looking down

    @classmethod
    def from_fov(cls, width: int, height: int, hfov_deg: float, *, position: tuple[float, float, float] = (0, 0, 0),
                 pitch: float = 0.0, frame_id: str = '') -> CameraModel:
        """A centred pinhole with square pixels and the given horizontal field of view (what a renderer makes)."""
        f = (width / 2.0) / math.tan(math.radians(hfov_deg) / 2.0)
        k = (f, 0.0, (width - 1) / 2.0, 0.0, f, (height - 1) / 2.0, 0.0, 0.0, 1.0)
        return cls(width, height, k, (0.0,) * 5, 'plumb_bob', frame_id, tuple(map(float, position)),  # type: ignore[arg-type]
                   float(pitch))

    @classmethod
    def from_camera_info(cls, k: list[float] | tuple[float, ...] | np.ndarray, width: int, height: int, *,
                         position: tuple[float, float, float] = (0.0, 0.0, 0.0), pitch: float = 0.0) -> CameraModel:
        """Intrinsics from a CameraInfo, for projecting: CameraModelError when they are unusable."""
        K = tuple(float(v) for v in np.asarray(k, dtype=np.float64).reshape(-1))
        # a pinhole's K: finite, upper triangular with positive focal lengths and the last row 0 0 1 (else it cannot
        # be inverted: the floor warp and every projection back from pixels need that)
        pinhole = len(K) == 9 and all(map(math.isfinite, K)) and K[0] > 0 and K[4] > 0 and K[3] == 0.0 \
            and K[6:] == (0.0, 0.0, 1.0)
        if not pinhole or width <= 0 or height <= 0:
            raise CameraModelError(f'camera_info has no usable intrinsics (width {width}, height {height}, '
                                   f'K {list(K)}: finite, fx and fy > 0, upper triangular, the last row 0 0 1): '
                                   'is the camera calibrated?')
        return cls(int(width), int(height), K, position=position, pitch=pitch)

    # ---- intrinsics -------------------------------------------------------------------------------------------
    @property
    def calibrated(self) -> bool:
        return any(self.K)

    @property
    def matrix(self) -> np.ndarray:  # (3, 3)
        return np.asarray(self.K, dtype=np.float64).reshape(3, 3)

    @property
    def fx(self) -> float:
        return self.K[0]

    @property
    def fy(self) -> float:
        return self.K[4]

    @property
    def cx(self) -> float:
        return self.K[2]

    @property
    def cy(self) -> float:
        return self.K[5]

    @property
    def hfov_deg(self) -> float:
        return math.degrees(2.0 * math.atan((self.width / 2.0) / self.fx))

    @property
    def fovy_deg(self) -> float:
        """Vertical field of view (what MuJoCo's <camera fovy> takes)."""
        return math.degrees(2.0 * math.atan((self.height / 2.0) / self.fy))

    def scaled_to(self, width: int, height: int) -> CameraModel:
        """The same camera after resizing its images to width × height, as cv2.resize maps pixels: focal lengths (and
        skew) scale, the principal point maps pixel centre to pixel centre, c' = (c + 0.5)·s − 0.5."""
        if (width, height) == (self.width, self.height):
            return self
        sx, sy = width / self.width, height / self.height
        k = list(self.K)
        if self.calibrated:
            k[0], k[1], k[2] = k[0] * sx, k[1] * sx, (k[2] + 0.5) * sx - 0.5
            k[4], k[5] = k[4] * sy, (k[5] + 0.5) * sy - 0.5
        return replace(self, width=width, height=height, K=tuple(k))

    def projection(self) -> tuple[float, ...]:
        """P = [K | 0] (3×4 row-major), what a monocular camera without rectification reports."""
        k = self.K
        return (k[0], k[1], k[2], 0.0, k[3], k[4], k[5], 0.0, k[6], k[7], k[8], 0.0)

    # ---- extrinsics -------------------------------------------------------------------------------------------
    def rotation_base_optical(self) -> np.ndarray:
        """(3, 3): optical-frame vectors → base-frame vectors (its columns are the optical axes in the base frame)."""
        c, s = math.cos(self.pitch), math.sin(self.pitch)
        return np.array([[0.0, -s, c], [-1.0, 0.0, 0.0], [0.0, -c, -s]])

    # ---- projection -------------------------------------------------------------------------------------------
    def point_to_pixel(self, xyz: np.ndarray) -> np.ndarray:
        """(M, 3) points in the base frame → (M, 2) pixels; NaN for points behind the camera."""
        xyz = np.asarray(xyz, dtype=np.float64).reshape(-1, 3)
        optical = self.rotation_base_optical().T @ (xyz - np.asarray(self.position, dtype=np.float64)).T  # (3, M)
        with np.errstate(divide='ignore', invalid='ignore'):
            z = np.where(optical[2] > 1e-9, optical[2], np.nan)
            uvw = self.matrix @ (optical / z)
        return uvw[:2].T

    def floor_to_pixel(self, xy: np.ndarray) -> np.ndarray:
        """(M, 2) floor points (base frame) → (M, 2) pixels; NaN for points behind the camera."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        return self.point_to_pixel(np.column_stack([xy, np.zeros(len(xy))]))

    def _rays(self, uv: np.ndarray) -> np.ndarray:
        """(M, 2) pixels → (3, M) their rays' directions in the base frame (unnormalised)."""
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        return self.rotation_base_optical() @ np.linalg.solve(self.matrix, np.column_stack([uv, np.ones(len(uv))]).T)

    def pixel_to_floor(self, uv: np.ndarray) -> np.ndarray:
        """(M, 2) pixels → (M, 2) floor points (x, y) in the base frame; NaN at or above the horizon."""
        rays = self._rays(uv)
        px, py, pz = self.position
        with np.errstate(divide='ignore', invalid='ignore'):
            s = np.where(rays[2] < -1e-9, -pz / rays[2], np.nan)
        return np.column_stack([px + s * rays[0], py + s * rays[1]])

    def height_above(self, uv: np.ndarray, floor: np.ndarray) -> np.ndarray:
        """(M, 2) pixels and (M, 2) floor points (x, y, base frame) → (M,) height (m) of the point on each pixel's
        ray that stands upright over its floor point's distance from the camera: how tall a thing touching the
        floor there must be to reach that pixel. NaN where the ray does not get that far."""
        floor = np.asarray(floor, dtype=np.float64).reshape(-1, 2)
        rays = self._rays(uv)
        px, py, pz = self.position
        distance = np.hypot(floor[:, 0] - px, floor[:, 1] - py)
        with np.errstate(divide='ignore', invalid='ignore'):
            along = np.hypot(rays[0], rays[1])
            return np.where(along > 1e-9, pz + distance / along * rays[2], np.nan)

    @functools.cached_property
    def _floor_plane(self) -> tuple[np.ndarray, np.ndarray]:
        """(3, 3) floor (x, y, 1) in the base frame → pixel, and its inverse: built once (the camera is frozen)."""
        floor = self.matrix @ self.rotation_base_optical().T @ np.column_stack(
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], -np.asarray(self.position, dtype=np.float64)])
        return floor, np.linalg.inv(floor)

    @functools.cached_property
    def _turn_basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """K·Rᵀ, R and K⁻¹ (R = `rotation_base_optical`) of `rotation_homography`, built once."""
        optical = self.rotation_base_optical()
        return self.matrix @ optical.T, optical, np.linalg.inv(self.matrix)

    def floor_homography(self, move: tuple[float, float, float]) -> np.ndarray:
        """(3, 3) pixels now → pixels of the same floor points after the robot moves by `move` = (x, y, yaw) in its
        frame now: the ground-plane homography. Exact for floor pixels (below the horizon); at the horizon it meets
        `rotation_homography`."""
        floor, to_floor = self._floor_plane
        x, y, yaw = move
        c, s = math.cos(yaw), math.sin(yaw)
        to_after = np.array([[c, s, -(c * x + s * y)], [-s, c, s * x - c * y], [0.0, 0.0, 1.0]])   # floor, 2-D
        return floor @ to_after @ to_floor

    def rotation_homography(self, yaw: float) -> np.ndarray:
        """(3, 3) pixels now → pixels of the same distant points after the robot turns by `yaw` (the homography of
        the plane at infinity; translation does not move what is far away)."""
        c, s = math.cos(yaw), math.sin(yaw)
        turn = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])     # base vectors before → after the turn
        to_pixel, optical, from_pixel = self._turn_basis
        return to_pixel @ turn @ optical @ from_pixel

    def horizon_row(self) -> float:
        """Image row (v) of the horizon: rows below it see the floor."""
        return self.cy - self.fy * math.tan(self.pitch)

    def bearing_of_column(self, u: np.ndarray) -> np.ndarray:
        """Image columns → bearing in the base frame (rad, left positive) of the vertical plane through them."""
        u = np.asarray(u, dtype=np.float64)
        return np.arctan2(-(u - self.cx) / self.fx, 1.0)

    def project(self, points: np.ndarray, base_pose: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> np.ndarray:
        """(N, 3) world points seen from a robot at `base_pose` = (x, y, yaw) → (N, 2) pixels; NaN where a point is
        behind the camera or outside the image."""
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        bx, by, byaw = base_pose
        c, s = math.cos(byaw), math.sin(byaw)
        rel = pts - np.array([bx, by, 0.0])
        local = np.stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1], rel[:, 2]], axis=1)
        out = self.point_to_pixel(local)
        u, v = out[:, 0], out[:, 1]
        with np.errstate(invalid='ignore'):
            bad = ~np.isfinite(u) | (u < -0.5) | (u > self.width - 0.5) | (v < -0.5) | (v > self.height - 0.5)
        out[bad] = np.nan
        return out


def rescale_pixels(pixels: np.ndarray, from_size: tuple[int, int], to_size: tuple[int, int]) -> np.ndarray:
    """(u, v) pixel coordinates in an image of (width, height) `from_size` → in its resize to `to_size` (cv2.resize's
    pixel-centre alignment: u' = (u + 0.5)·W'/W − 0.5)."""
    sx = to_size[0] / from_size[0]
    sy = to_size[1] / from_size[1]
    out = np.array(pixels, dtype=float, copy=True)
    out[..., 0] = (out[..., 0] + 0.5) * sx - 0.5
    out[..., 1] = (out[..., 1] + 0.5) * sy - 0.5
    return out
