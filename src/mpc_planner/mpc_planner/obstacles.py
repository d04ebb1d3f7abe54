"""Sources of future obstacles, behind one interface so the closed-loop comparison between them is fair.

`prom_net`: foreground of the predicted frames → ground contacts → floor points per frame, and the growth of the
foreground area (the paper's signal); `constant_velocity`: the largest blob of the camera frames, tracked and moved
on at constant velocity; `reactive`: that blob held still; `oracle`: a simulator's ground truth. Each returns an
`ObstacleForecast` in the robot frame at the prediction's stamp (or at the forecast's `pose`); `build_cost_map`
turns points per future time into the inflated cost layers the obstacles critic reads.
"""
from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import Protocol

import cv2
import numpy as np
from prom_common.camera import CameraModel
from prom_common.floor_warp import warp

from mpc_planner.config import PlannerConfig
from mpc_planner.data import CameraFrame, EgoMotion, ObstacleCostMap, ObstacleForecast, PredictedFrames
from mpc_planner.errors import UnknownComponentError
from mpc_planner.foreground import (
    BackgroundModel,
    MovingBackground,
    blob_bottom_centre,
    drop_low,
    foreground_masks,
    ground_contacts,
)
from mpc_planner.optimizer import relative_pose

# Frames the background must hold before foreground means anything (before that the robot waits).
MIN_BACKGROUND_FRAMES = 5


class ObstaclePredictor(Protocol):
    name: str

    def observe(self, frame: CameraFrame, camera: CameraModel | None) -> None:
        """A camera frame as it arrives, and the camera model if known yet (predictors that do not need frames
        ignore them)."""

    def forecast(self, prediction: PredictedFrames, camera: CameraModel, ego: EgoMotion | None = None
                 ) -> ObstacleForecast | None:
        """Obstacles at the prediction's future times; None while the predictor is not ready yet. `ego`: where the
        camera is for the prediction's frames (for predictors that compensate the robot's own motion)."""


def _on_floor(points: np.ndarray) -> np.ndarray:
    return points[np.isfinite(points).all(axis=1)]


def _bearing(points: np.ndarray) -> float:
    if len(points) == 0:
        return 0.0
    centre = points.mean(axis=0)
    return float(np.arctan2(centre[1], centre[0]))


def _compose(pose: np.ndarray, move: np.ndarray) -> np.ndarray:
    """The pose reached by `move` ((3,) or (2, M) points, in the frame of `pose`) from `pose`."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    x, y = pose[0] + c * move[0] - s * move[1], pose[1] + s * move[0] + c * move[1]
    return np.array([x, y, pose[2] + move[2]]) if np.ndim(move) == 1 else np.array([x, y])


def obstacle_mask(frame: np.ndarray, background: np.ndarray, camera: CameraModel, config: PlannerConfig
                  ) -> np.ndarray:
    """(H, W) bool: the foreground of `frame` against `background` that stands high enough to be an obstacle (the
    planner's foreground_threshold, min_blob_pixels and min_obstacle_height), `camera` at the frame's size."""
    return obstacle_masks(frame[None], background[None], camera, config)[0]


def obstacle_masks(frames: np.ndarray, backgrounds: np.ndarray, camera: CameraModel, config: PlannerConfig
                   ) -> np.ndarray:
    """(K, H, W) bool: `obstacle_mask` of each frame, against its own background or one (1, H, W) for all."""
    masks = foreground_masks(frames, backgrounds, config.foreground_threshold, config.min_blob_pixels)
    if config.min_obstacle_height > 0.0:
        masks = np.stack([drop_low(m, camera, config.min_obstacle_height) for m in masks])
    return masks


def area_growth_from_distance(points: list[np.ndarray], now_points: np.ndarray) -> np.ndarray:
    """(K,) apparent-area growth of obstacles given as floor points: area ∝ 1 / distance², relative to now."""
    def nearest(p: np.ndarray) -> float:
        return float(np.min(np.hypot(p[:, 0], p[:, 1]))) if len(p) else np.inf
    d0 = nearest(now_points)
    growth = [max(0.0, (d0 / max(nearest(p), 1e-3)) ** 2 - 1.0) if np.isfinite(d0) and len(p) else 0.0
              for p in points]
    return np.asarray(growth)


def own_frames(prediction: PredictedFrames) -> int:
    """How many of a prediction's frames, from the first, the model made: up to the first one the predictor's
    fallback held (at least one). A held frame is the newest camera frame, so an obstacle stands still in it where
    it is now; a forecast through it would read a crosser as stopping, and its motion from the first to the last
    frame as too slow. Cut there, the forecast ends at the model's last frame and the planner moves its obstacles
    on from it (obstacle_extrapolation), as it does past any forecast's end."""
    held = prediction.held
    if held is None or not held.any():
        return len(prediction.frames)
    return max(1, int(np.argmax(held)))


class PromNetPredictor:
    """Obstacles from the predicted frames. The background is estimated from the prediction stream itself (the
    first predicted frame of each recent prediction), not from the camera: the predicted frames are blurred and
    tone-shifted by the network, and a crisp camera background would light up that blur as foreground; it also costs
    no second image subscription and no resize or time alignment. With `background_compensation` (and `ego`), the
    remembered frames are warped by the robot's own motion: to the view of the first predicted frame for the median,
    and that background to each predicted frame's planned view. A prediction conditioned on the planned motion (its
    `planned`) is compensated so whatever the setting: its frames are seen from those views. The forecast is of
    the model's own frames only (`own_frames`): it ends before the first one the predictor's fallback held."""

    name = 'prom_net'

    def __init__(self, config: PlannerConfig) -> None:
        self.config = config
        self.background = BackgroundModel(config.background_frames)
        self.moving = MovingBackground(config.background_frames)

    def observe(self, frame: CameraFrame, camera: CameraModel | None) -> None:
        pass

    def forecast(self, prediction: PredictedFrames, camera: CameraModel, ego: EgoMotion | None = None
                 ) -> ObstacleForecast | None:
        frames = prediction.frames[:own_frames(prediction)]          # (K, H, W): the model's, up to a held one
        K, H, W = frames.shape
        cam = camera.scaled_to(W, H)
        compensated = (self.config.background_compensation or prediction.planned is not None) and ego is not None
        if compensated:
            assert ego is not None
            views = [_compose(ego.pose, ego.future[k]) for k in range(K)]   # each frame's view, odometry frame
            self.moving.update(frames[0], views[0])
            if len(self.moving) < min(MIN_BACKGROUND_FRAMES, self.config.background_frames):
                return None
            first = self.moving.estimate(views[0], cam)
            assert first is not None
            backgrounds = np.stack([first] + [warp(first, cam, tuple(relative_pose(views[k], views[0])),
                                                   outside=np.nan) for k in range(1, K)])
        else:
            self.background.update(frames[0])
            if len(self.background) < min(MIN_BACKGROUND_FRAMES, self.config.background_frames):
                return None
            estimate = self.background.estimate()
            assert estimate is not None
            backgrounds = estimate[None]
        masks = obstacle_masks(frames, backgrounds, cam, self.config)   # the K frames at once
        columns = masks.sum(axis=1)                                      # (K, W) foreground pixels per column
        areas = columns.sum(axis=1).astype(np.float64)
        seen = areas > 0   # the bearing of each frame's foreground: of its mean column
        bearings = np.zeros(K)
        bearings[seen] = cam.bearing_of_column(columns[seen] @ np.arange(W) / areas[seen])
        contacts = [ground_contacts(mask) for mask in masks]
        on_floor = np.split(cam.pixel_to_floor(np.concatenate(contacts)),   # one projection for all K frames
                            np.cumsum([len(c) for c in contacts])[:-1])
        points = []
        for k in range(K):
            floor = _on_floor(on_floor[k])   # in the robot frame of the view
            if compensated and ego is not None:   # frame k is seen from its planned pose: into the stamp's frame
                floor = _compose(ego.future[k], floor.T).T if len(floor) else floor
            points.append(floor)
        # growth relative to the first predicted frame, over at least 1 % of the image so specks do not explode
        reference = max(areas[0], 0.01 * H * W)
        growth = np.clip((areas - areas[0]) / reference, 0.0, None)
        return ObstacleForecast(prediction.stamp, prediction.frame_period, points, growth, bearings, from_frames=True)


class ConstantVelocityPredictor:
    """The baseline: the largest foreground blob in the camera frames, its floor contact tracked over the last
    `track_frames` frames, a least-squares velocity, and its contact points moved along it.

    The camera moves with the robot, so the track is kept in one fixed frame (the planner's start frame, through
    each frame's `pose`): the velocity is the obstacle's own, not minus the robot's. The forecast is given in the
    robot frame of the newest observed frame (its `pose` says where that was)."""

    name = 'constant_velocity'

    def __init__(self, config: PlannerConfig) -> None:
        self.config = config
        self.background = BackgroundModel(config.background_frames)
        self.moving = MovingBackground(config.background_frames)   # with background_compensation
        self.track: deque[tuple[float, np.ndarray]] = deque(maxlen=config.track_frames)  # (stamp, (2,) fixed frame)
        self.latest_points = np.zeros((0, 2))   # (M, 2) in the robot frame at latest_pose
        self.latest_pose = np.zeros(3)
        self.latest_stamp = -np.inf

    def reset(self) -> None:
        """Forget the track (a new stream, or a new start frame); the background is kept."""
        self.track.clear()
        self.latest_points = np.zeros((0, 2))
        self.latest_pose = np.zeros(3)
        self.latest_stamp = -np.inf

    def rebase(self, transform: np.ndarray) -> None:
        """The planner's world frame moved (to the odometry frame): so does the track; `transform` is the old
        frame's pose (x, y, yaw) in the new one."""
        self.track = deque(((t, _rotate(p, transform[2]) + transform[:2]) for t, p in self.track),
                           maxlen=self.track.maxlen)
        self.latest_pose = np.array([*(_rotate(self.latest_pose[:2], transform[2]) + transform[:2]),
                                     self.latest_pose[2] + transform[2]])

    def observe(self, frame: CameraFrame, camera: CameraModel | None) -> None:
        pose = np.zeros(3) if frame.pose is None else np.asarray(frame.pose, dtype=np.float64)
        # on a moving camera each remembered frame is warped to this one's view before the median
        compensated = self.config.background_compensation and frame.pose is not None
        model = self.moving if compensated else self.background
        if compensated:
            self.moving.update(frame.image, pose)
        else:
            self.background.update(frame.image)
        if camera is None or len(model) < min(MIN_BACKGROUND_FRAMES, self.config.background_frames):
            return
        if self.track and frame.stamp <= self.track[-1][0]:
            self.track.clear()   # time went back (a replay restarted): a velocity across it would be made up
        H, W = frame.image.shape
        cam = camera.scaled_to(W, H)
        background = self.moving.estimate(pose, cam) if compensated else self.background.estimate()
        assert background is not None
        mask = obstacle_mask(frame.image, background, cam, self.config)
        self.latest_stamp, self.latest_pose = frame.stamp, pose
        self.latest_points = _on_floor(cam.pixel_to_floor(ground_contacts(mask)))
        bottom = blob_bottom_centre(mask)
        where = None if bottom is None else cam.pixel_to_floor(bottom)[0]
        if where is None or not np.isfinite(where).all():
            self.track.clear()   # lost it: a velocity across the gap would be made up
            return
        self.track.append((frame.stamp, _rotate(where, pose[2]) + pose[:2]))

    def velocity(self) -> np.ndarray:
        """(2,) m/s of the tracked blob's floor contact in the fixed frame; zero until two frames are tracked."""
        if len(self.track) < 2:
            return np.zeros(2)
        t = np.array([s for s, _ in self.track])
        xy = np.stack([p for _, p in self.track])                   # (T, 2)
        t = t - t.mean()
        denominator = float(t @ t)
        return (t @ (xy - xy.mean(axis=0))) / denominator if denominator > 0 else np.zeros(2)

    def forecast(self, prediction: PredictedFrames, camera: CameraModel, ego: EgoMotion | None = None
                 ) -> ObstacleForecast | None:
        if not np.isfinite(self.latest_stamp):
            return None
        K = prediction.frames.shape[0]
        v = _rotate(self.velocity(), -self.latest_pose[2])          # in the robot frame at latest_pose
        times = prediction.stamp + prediction.frame_period * np.arange(1, K + 1) - self.latest_stamp
        points = [self.latest_points + v * t for t in times]
        growth = area_growth_from_distance(points, self.latest_points)
        return ObstacleForecast(prediction.stamp, prediction.frame_period, points, growth,
                                np.array([_bearing(p) for p in points]), pose=self.latest_pose.copy())


class ReactivePredictor(ConstantVelocityPredictor):
    """What a planner without prediction does: the obstacles of the newest camera frame, held still."""

    name = 'reactive'

    def velocity(self) -> np.ndarray:
        return np.zeros(2)


def _rotate(xy: np.ndarray, angle: float) -> np.ndarray:
    """(2,) or (M, 2) vectors rotated by angle (rad, counter-clockwise)."""
    c, s = np.cos(angle), np.sin(angle)
    return xy @ np.array([[c, s], [-s, c]])


class OraclePredictor:
    """Ground truth from a simulator: call `set_future(centres, radii)` with where each obstacle will be at the
    next prediction's future times; obstacles become points on their outlines."""

    name = 'oracle'

    def __init__(self, config: PlannerConfig) -> None:
        self.config = config
        self.centres = np.zeros((0, 0, 2))   # (K, M, 2) robot frame at the prediction's stamp
        self.radii = np.zeros(0)            # (M,)

    def observe(self, frame: CameraFrame, camera: CameraModel | None) -> None:
        pass

    def set_future(self, centres: np.ndarray, radii: np.ndarray) -> None:
        self.centres, self.radii = np.asarray(centres, dtype=np.float64), np.asarray(radii, dtype=np.float64)

    def forecast(self, prediction: PredictedFrames, camera: CameraModel, ego: EgoMotion | None = None
                 ) -> ObstacleForecast | None:
        K = prediction.frames.shape[0]
        if self.centres.shape[0] < K:
            return ObstacleForecast.empty(prediction.stamp, prediction.frame_period, K)
        angles = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
        ring = np.stack([np.cos(angles), np.sin(angles)], axis=-1)                      # (16, 2)
        points = [(self.centres[k][:, None, :] + self.radii[:, None, None] * ring).reshape(-1, 2) for k in range(K)]
        now = (self.centres[0][:, None, :] + self.radii[:, None, None] * ring).reshape(-1, 2)
        growth = area_growth_from_distance(points, now)
        return ObstacleForecast(prediction.stamp, prediction.frame_period, points, growth,
                                np.array([_bearing(p) for p in points]))


PREDICTORS: dict[str, Callable[[PlannerConfig], ObstaclePredictor]] = {
    'prom_net': PromNetPredictor,
    'constant_velocity': ConstantVelocityPredictor,
    'reactive': ReactivePredictor,
    'oracle': OraclePredictor,
}


def make_predictor(name: str, config: PlannerConfig) -> ObstaclePredictor:
    try:
        return PREDICTORS[name](config)
    except KeyError:
        raise UnknownComponentError(f"obstacle predictor '{name}' is not registered; "
                                    f"choose from {', '.join(PREDICTORS)}") from None


def build_cost_map(points: list[np.ndarray], stamp: float, frame_period: float,
                   config: PlannerConfig) -> ObstacleCostMap:
    """Per layer k (obstacle points (M, 2) at stamp + (k + 1) · frame_period): distance of every cell to the nearest
    point → 1 within the robot radius, then a quadratic fall-off to 0 at robot_radius + inflation_radius (as Nav2's
    inflation layer, in spirit). Only the box round each layer's points that the fall-off can reach is worked on
    (beyond it the cost is 0 anyway), and the boxes of all layers go through one distance transform and one pass of
    the fall-off, stacked with a gap wider than the fall-off between them, so no layer's points reach another's."""
    resolution = config.costmap_resolution
    G = int(round(config.costmap_size / resolution))
    origin = -0.5 * G * resolution
    reach = int(np.ceil((config.robot_radius + config.inflation_radius) / resolution))   # cells: farther, the cost is 0
    cost_map = ObstacleCostMap.zeros(stamp, frame_period, len(points), G, origin, resolution)
    boxes = []   # (layer, lower corner, upper corner, cells (j, i), first row in the stack)
    rows = 0
    for k, layer in enumerate(points):
        if len(layer) == 0:
            continue
        ij = np.floor((layer - origin) / resolution).astype(np.intp)
        ij = ij[((ij >= 0) & (ij < G)).all(axis=1)]
        if len(ij) == 0:
            continue
        lo, hi = np.maximum(ij.min(axis=0) - reach, 0), np.minimum(ij.max(axis=0) + reach + 1, G)
        boxes.append((k, lo, hi, ij, rows))
        rows += hi[1] - lo[1] + reach + 1
    if not boxes:
        return cost_map
    free = np.ones((rows, max(hi[0] - lo[0] for _, lo, hi, _, _ in boxes)), dtype=np.uint8)
    for _, lo, _, ij, row in boxes:
        free[row + ij[:, 1] - lo[1], ij[:, 0] - lo[0]] = 0
    distance = cv2.distanceTransform(free, cv2.DIST_L2, cv2.DIST_MASK_PRECISE) * resolution
    beyond = (distance - config.robot_radius) / max(config.inflation_radius, 1e-9)
    inflation = 0.8 * np.clip(1.0 - beyond, 0.0, 1.0) ** 2
    stacked = np.where(distance <= config.robot_radius, 1.0, inflation)
    for k, lo, hi, _, row in boxes:
        cost_map.cost[k, lo[1]:hi[1], lo[0]:hi[0]] = stacked[row:row + hi[1] - lo[1], :hi[0] - lo[0]]
    return cost_map
