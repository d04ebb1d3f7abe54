"""The camera model shared by the simulator, the manifest and the loader: a pinhole camera on a robot.

Frames used here (REP-103/REP-105 style):
- *base frame*: the robot's base_link, x forward, y left, z up, origin on the ground under the robot's centre.
  For the dataset the observer stands at the world origin, so base frame == world frame.
- *camera_link*: the camera body, x forward; its pose in the base frame is `position` and `rpy` (pitch > 0 looks down).
- *camera_optical_frame*: x right, y down, z forward (what `sensor_msgs/CameraInfo` assumes).

Pixel coordinates follow OpenCV: pixel (u, v) = column, row, and the centre of the top-left pixel is (0, 0), so the
principal point of a centred sensor is ((W - 1) / 2, (H - 1) / 2). MuJoCo renders square pixels from a vertical
field of view, so fx == fy.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

# A wide webcam / GoPro in its "linear" (undistorted) mode: about 100 degrees horizontally.
DEFAULT_HFOV_DEG = 100.0


@dataclass(frozen=True)
class CameraModel:
    width: int = 320
    height: int = 240
    hfov_deg: float = DEFAULT_HFOV_DEG
    position: tuple[float, float, float] = (0.0, 0.0, 0.3)  # camera_link in the base frame, metres
    pitch_deg: float = 8.0  # tilt down from horizontal
    frame_id: str = 'camera_optical_frame'

    # ---- intrinsics -------------------------------------------------------------------------------------------
    @property
    def fx(self) -> float:
        return (self.width / 2.0) / math.tan(math.radians(self.hfov_deg) / 2.0)

    @property
    def fy(self) -> float:
        return self.fx  # square pixels

    @property
    def cx(self) -> float:
        return (self.width - 1) / 2.0

    @property
    def cy(self) -> float:
        return (self.height - 1) / 2.0

    @property
    def fovy_deg(self) -> float:
        """Vertical field of view, what MuJoCo's <camera fovy> takes."""
        return math.degrees(2.0 * math.atan((self.height / 2.0) / self.fy))

    @property
    def K(self) -> np.ndarray:  # (3, 3)
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    # ---- extrinsics -------------------------------------------------------------------------------------------
    def axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(forward, right, up) unit vectors of the camera in the base frame."""
        p = math.radians(self.pitch_deg)
        forward = np.array([math.cos(p), 0.0, -math.sin(p)])
        right = np.array([0.0, -1.0, 0.0])
        up = np.array([math.sin(p), 0.0, math.cos(p)])
        return forward, right, up

    def rotation_base_optical(self) -> np.ndarray:  # (3, 3): columns are the optical axes in the base frame
        forward, right, up = self.axes()
        return np.stack([right, -up, forward], axis=1)

    def mujoco_xyaxes(self) -> str:
        """MuJoCo's camera looks along its -z with +y up: xyaxes = (right, up)."""
        _, right, up = self.axes()
        return ' '.join(f'{v:.9g}' for v in (*right, *up))

    # ---- projection -------------------------------------------------------------------------------------------
    def project(self, points_base: np.ndarray, base_pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
                K: np.ndarray | None = None) -> np.ndarray:
        """Pixel (u, v) of each point given in the world; `base_pose` = (x, y, yaw) of the robot carrying the camera;
        `K` overrides the intrinsics (e.g. a manifest's, when they are not this model's centred pinhole).

        points_base: (N, 3) -> (N, 2) float; NaN where the point is behind the camera or outside the image.
        """
        fx, fy, cx, cy = (self.fx, self.fy, self.cx, self.cy) if K is None else (K[0, 0], K[1, 1], K[0, 2], K[1, 2])
        pts = np.asarray(points_base, dtype=float).reshape(-1, 3)
        bx, by, byaw = base_pose
        c, s = math.cos(byaw), math.sin(byaw)
        rel = pts - np.array([bx, by, 0.0])
        local = np.stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1], rel[:, 2]], axis=1)
        optical = (local - np.asarray(self.position)) @ self.rotation_base_optical()  # (N, 3)
        z = optical[:, 2]
        with np.errstate(divide='ignore', invalid='ignore'):
            u = fx * optical[:, 0] / z + cx
            v = fy * optical[:, 1] / z + cy
        out = np.stack([u, v], axis=1)
        bad = (z <= 1e-6) | (u < -0.5) | (u > self.width - 0.5) | (v < -0.5) | (v > self.height - 0.5)
        out[bad] = np.nan
        return out

    # ---- manifest / CameraInfo ----------------------------------------------------------------------------------
    def to_manifest(self) -> dict[str, Any]:
        return {
            'width': self.width,
            'height': self.height,
            'K': [float(v) for v in self.K.reshape(-1)],
            'D': [0.0, 0.0, 0.0, 0.0, 0.0],
            'distortion_model': 'plumb_bob',
            'frame_id': self.frame_id,
            'hfov_deg': self.hfov_deg,
            'extrinsics': {
                'position': [float(v) for v in self.position],
                'rpy': [0.0, math.radians(self.pitch_deg), 0.0],
                'frame': 'observer base_link',
            },
        }

    @classmethod
    def from_manifest(cls, camera: dict[str, Any]) -> CameraModel:
        """The camera a manifest entry describes (our own pinhole model: centred principal point, fx == fy)."""
        width, height = int(camera['width']), int(camera['height'])
        fx = float(camera['K'][0])
        hfov = math.degrees(2.0 * math.atan((width / 2.0) / fx))
        ext = camera.get('extrinsics', {})
        position = tuple(float(v) for v in ext.get('position', (0.0, 0.0, 0.3)))
        pitch = math.degrees(float(ext.get('rpy', (0.0, 0.0, 0.0))[1]))
        return cls(width=width, height=height, hfov_deg=hfov, position=position,  # type: ignore[arg-type]
                   pitch_deg=pitch, frame_id=str(camera.get('frame_id', 'camera_optical_frame')))

    def resized(self, width: int, height: int) -> CameraModel:
        """The same camera rendering at another resolution (same field of view horizontally)."""
        return CameraModel(width=width, height=height, hfov_deg=self.hfov_deg, position=self.position,
                           pitch_deg=self.pitch_deg, frame_id=self.frame_id)


def rescale_pixels(pixels: np.ndarray, from_size: tuple[int, int], to_size: tuple[int, int]) -> np.ndarray:
    """Map (u, v) pixel coordinates from an image of (width, height) `from_size` to a resized one (cv2.resize's
    pixel-centre alignment: u' = (u + 0.5) * W'/W - 0.5)."""
    sx = to_size[0] / from_size[0]
    sy = to_size[1] / from_size[1]
    out = np.array(pixels, dtype=float, copy=True)
    out[..., 0] = (out[..., 0] + 0.5) * sx - 0.5
    out[..., 1] = (out[..., 1] + 0.5) * sy - 0.5
    return out
