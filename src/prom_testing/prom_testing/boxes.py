"""A tiny synthetic camera for tests, benchmarks and demos: a grey floor, a lighter wall above the horizon, and
box obstacles standing on the floor (their faces towards the camera), rendered through a `CameraModel`."""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from mpc_planner.data import PredictedFrames
from prom_common.camera import CameraModel

FLOOR, WALL, OBSTACLE = 110, 170, 30


@dataclass(frozen=True)
class Box:
    x: float            # m, robot frame, centre of the face towards the camera
    y: float
    width: float = 0.3
    height: float = 0.4


def camera_64(mount_height: float = 0.3, pitch: float = 0.0, hfov: float = 1.2) -> CameraModel:
    """A 320 × 240 camera (as the simulator's) seen through its 64 × 64 resize."""
    f = 160.0 / np.tan(hfov / 2)
    K = (f, 0.0, 159.5, 0.0, f, 119.5, 0.0, 0.0, 1.0)
    return CameraModel(320, 240, K, position=(0.0, 0.0, mount_height), pitch=pitch).scaled_to(64, 64)


def render(camera: CameraModel, boxes: Sequence[Box]) -> np.ndarray:
    """(H, W) uint8 frame of the boxes on the floor."""
    H, W = camera.height, camera.width
    image = np.full((H, W), FLOOR, dtype=np.uint8)
    horizon = camera.point_to_pixel(np.array([[1e6, 0.0, camera.position[2]]]))[0, 1]
    image[: int(np.clip(np.floor(horizon + 0.5), 0, H))] = WALL
    u, v = np.arange(W), np.arange(H)
    for box in sorted(boxes, key=lambda b: -b.x):   # far boxes first, near ones paint over them
        corners = np.array([[box.x, box.y + s * box.width / 2, z] for s in (-1, 1) for z in (0.0, box.height)])
        pixels = camera.point_to_pixel(corners)
        if not np.isfinite(pixels).all():
            continue
        (u0, v0), (u1, v1) = pixels.min(axis=0), pixels.max(axis=0)
        rows, cols = (v >= v0) & (v <= v1), (u >= u0) & (u <= u1)
        image[np.ix_(rows, cols)] = OBSTACLE
    return image


def floor_under_pixels(camera: CameraModel, pose: Sequence[float]) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """For every pixel, row by row: the floor point it sees, (H·W, 2) in the robot frame (NaN at or above the
    horizon), and its world x, y with the robot at `pose` (x, y, yaw): what a texture fixed in the world is drawn
    from."""
    H, W = camera.height, camera.width
    u, v = np.meshgrid(np.arange(W, dtype=float), np.arange(H, dtype=float))
    xy = camera.pixel_to_floor(np.column_stack([u.ravel(), v.ravel()]))
    c, s = np.cos(pose[2]), np.sin(pose[2])
    return xy, (pose[0] + c * xy[:, 0] - s * xy[:, 1], pose[1] + s * xy[:, 0] + c * xy[:, 1])


def render_textured(camera: CameraModel, pose: Sequence[float], boxes: Sequence[Box] = ()) -> np.ndarray:
    """(H, W) uint8 frame from a robot at `pose` (x, y, yaw, world frame) of a floor with a smooth texture fixed in
    the world (±50 grey levels: a moving camera sees it move), and `boxes` given in the world frame. The texture
    fades out beyond 3 m, where a real camera's pixels would average it (point-sampled, it would alias there)."""
    H, W = camera.height, camera.width
    xy, (wx, wy) = floor_under_pixels(camera, pose)
    fade = np.exp(-(np.hypot(xy[:, 0], xy[:, 1]) / 3.0) ** 4)
    floor = (FLOOR + 50.0 * fade * np.sin(5.0 * wx) * np.cos(4.0 * wy)).reshape(H, W)
    seen = []
    c, s = np.cos(pose[2]), np.sin(pose[2])
    for box in boxes:   # into the robot frame, facing the camera
        dx, dy = box.x - pose[0], box.y - pose[1]
        seen.append(Box(c * dx + s * dy, -s * dx + c * dy, box.width, box.height))
    image = render(camera, seen)
    return np.where(np.isfinite(floor) & (image == FLOOR), np.nan_to_num(floor), image).astype(np.uint8)


def prediction(camera: CameraModel, boxes_per_frame: Sequence[Sequence[Box]], stamp: float,
               frame_period: float = 0.1, latent_shape: tuple[int, ...] = (32, 8, 8)) -> PredictedFrames:
    """A PredictedFrames whose frame k renders boxes_per_frame[k]."""
    frames = np.stack([render(camera, boxes) for boxes in boxes_per_frame])
    return PredictedFrames(stamp, frame_period, frames, np.zeros(latent_shape, dtype=np.float32), 'synthetic')


def crossing(x: float, y0: float, vy: float, frames: int, frame_period: float) -> list[list[Box]]:
    """A box at distance x crossing sideways at vy (m/s) from y0 at the stamp, for frames at stamp + (k + 1)·period."""
    return [[Box(x, y0 + vy * (k + 1) * frame_period)] for k in range(frames)]


@dataclass
class Drive:
    times: np.ndarray       # (T,) s
    poses: np.ndarray       # (T, 3) robot pose in the start frame after each cycle
    commands: np.ndarray    # (T, 2) v, w
    clearance: np.ndarray   # (T,) m from the robot centre to the nearest box face (inf without boxes)
    statuses: list[str]


def drive(planner: Any, camera: CameraModel, boxes_at: Callable[[float], Sequence[Box]], cycles: int,
          frame_period: float = 0.1) -> Drive:
    """Closed loop on the synthetic camera: each cycle renders the next `planner.config.horizon` frames of the world
    (boxes given in the start frame) from where the robot is, hands them over as a prediction stamped now, and
    steps the planner; the robot executes its commands exactly (so its dead reckoning is the truth)."""
    from mpc_planner.optimizer import relative_pose

    times, poses, commands, clearance, statuses = [], [], [], [], []
    for i in range(cycles):
        t = i * frame_period
        here = planner.pose_at(t)   # where the robot is at the stamp: the last cycle's pose, driven on to t

        def seen(boxes: Sequence[Box], here: np.ndarray = here) -> list[Box]:
            out = []
            for b in boxes:
                x, y, _ = relative_pose(np.array([b.x, b.y, 0.0]), here)
                out.append(Box(float(x), float(y), b.width, b.height))
            return out

        frames = [seen(boxes_at(t + (k + 1) * frame_period)) for k in range(planner.config.horizon)]
        planner.on_prediction(prediction(camera, frames, stamp=t, frame_period=frame_period), t)
        plan = planner.step(t)
        times.append(t)
        poses.append(planner.pose.copy())
        commands.append(plan.command)
        statuses.append(plan.status)
        gaps = [np.hypot(b.x - planner.pose[0], np.clip(planner.pose[1], b.y - b.width / 2, b.y + b.width / 2)
                         - planner.pose[1]) for b in boxes_at(t)]
        clearance.append(min(gaps, default=np.inf))
    return Drive(np.array(times), np.array(poses), np.array(commands), np.array(clearance), statuses)
