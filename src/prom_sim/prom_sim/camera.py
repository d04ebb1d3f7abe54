"""The simulator's camera: the lens and mounting its datasets and closed loop use, and how MuJoCo is told of it.

The model itself is prom_common.camera's pinhole. MuJoCo renders square pixels from a vertical field of view, so
fx == fy and the principal point is the image centre.
"""
from __future__ import annotations

import math

from prom_common.camera import CameraModel

# A wide webcam / GoPro in its "linear" (undistorted) mode: about 100 degrees horizontally.
DEFAULT_HFOV_DEG = 100.0
MOUNT_POSITION = (0.0, 0.0, 0.3)   # camera_link in the base frame, metres
MOUNT_PITCH_DEG = 8.0              # tilt down from horizontal
FRAME_ID = 'camera_optical_frame'


def sim_camera(width: int = 320, height: int = 240, hfov_deg: float = DEFAULT_HFOV_DEG,
               position: tuple[float, float, float] = MOUNT_POSITION, pitch_deg: float = MOUNT_PITCH_DEG,
               ) -> CameraModel:
    """The simulated camera at width × height."""
    return CameraModel.from_fov(width, height, hfov_deg, position=position, pitch=math.radians(pitch_deg),
                                frame_id=FRAME_ID)


def mujoco_xyaxes(camera: CameraModel) -> str:
    """MuJoCo's camera looks along its -z with +y up: xyaxes = (right, up) in the base frame."""
    rotation = camera.rotation_base_optical()
    right, up = rotation[:, 0], -rotation[:, 1]
    return ' '.join(f'{v + 0.0:.9g}' for v in (*right, *up))   # + 0.0: no '-0'
