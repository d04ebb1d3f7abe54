"""Obstacles past the forecast: their motion after its last frame, and a world-frame memory of those out of view.

A forecast is split into obstacles (clusters of its points); each gets a velocity from where its cluster is at the
forecast's first and last frames, or (`tracked`) from where it was at the first frames of the last forecasts. Past
the last frame an obstacle keeps that velocity (or is held, by configuration). One that the forecast's first frame
has and its last frame has nothing near enough to be is still an obstacle, where the first frame had it, when the
frames are predicted images (they lost it, or it leaves the view); the planner puts it into the frames' own cost
layers as well as those past them.
The memory keeps each obstacle of the last forecasts in the odometry frame; while it is out of the camera's view it
stays in the cost, moved on at its velocity, until `memory_timeout` after it was last forecast.
"""
from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from mpc_planner.data import ObstacleForecast

CLUSTER_LINK = 0.3   # m: points closer than this belong to one obstacle
MAX_OBSTACLE_SPEED = 1.0   # m/s: a cluster farther from its first-frame match than this allows is a new obstacle


@dataclass
class Obstacle:
    """One obstacle: its points at `time` and its velocity, in one frame (the forecast's, or the odometry frame)."""
    points: np.ndarray            # (M, 2) m
    velocity: np.ndarray          # (2,) m/s
    time: float                   # s, node clock
    seen: float                   # stamp of the forecast it last came from
    origin: np.ndarray | None = None   # (2,) its cluster's centre at the forecast's first frame; None: no match
    lost: bool = False            # only the forecast's first frame has it (see obstacles_of)

    def at(self, t: float, extrapolate: bool = True) -> np.ndarray:
        """(M, 2) points at time t (moved at the velocity, or held where they were)."""
        return self.points + self.velocity * (t - self.time) if extrapolate else self.points

    def moved(self, pose: np.ndarray) -> Obstacle:
        """The same obstacle in the frame in which the current frame has pose (x, y, yaw)."""
        rotation = rotation_of(pose[2])
        return Obstacle(self.points @ rotation + pose[:2], self.velocity @ rotation, self.time, self.seen)


def rotation_of(yaw: float) -> np.ndarray:
    """(2, 2) for row vectors: p @ rotation_of(yaw) rotates p by +yaw (counter-clockwise)."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, s], [-s, c]])


def clusters(points: np.ndarray, link: float = CLUSTER_LINK) -> list[np.ndarray]:
    """Index arrays of the connected groups of points (single linkage at `link`); M is tens to a few hundred."""
    if len(points) == 0:
        return []
    near = np.hypot(*(points[:, None, :] - points[None, :, :]).transpose(2, 0, 1)) <= link   # (M, M)
    labels = np.arange(len(points))
    while True:   # each pass lowers every label to its smallest neighbour's; stops when no label changes
        lowered = np.where(near, labels[None, :], len(points)).min(axis=1)
        if np.array_equal(lowered, labels):
            break
        labels = lowered
    return [np.nonzero(labels == label)[0] for label in np.unique(labels)]


def obstacles_of(forecast: ObstacleForecast) -> list[Obstacle]:
    """The obstacles of a forecast at its last frame, in its frame, each with the velocity of its cluster between
    the first and the last frame (zero for a single-frame forecast, whose first frame is its last, or a cluster with
    no first-frame match); and, in a forecast from predicted frames, those of its first frame that no cluster of the
    last frame is near enough to be (the prediction lost them, or they leave the view), held at the first frame's
    time where it had them: a crosser that the prediction loses as it comes alongside must not drop out of the cost
    and the memory."""
    K = forecast.horizon
    last_time = forecast.stamp + K * forecast.frame_period
    span = (K - 1) * forecast.frame_period
    reach = MAX_OBSTACLE_SPEED * span + CLUSTER_LINK   # the farthest a cluster can have moved over the forecast
    first = [forecast.points[0][i] for i in clusters(forecast.points[0])]
    centres = np.array([f.mean(axis=0) for f in first]).reshape(-1, 2)
    last = first if K == 1 else [forecast.points[-1][i] for i in clusters(forecast.points[-1])]
    out, continued = [], np.zeros(len(first), bool)
    for points in last:
        velocity, origin = np.zeros(2), None
        if len(first):
            centre = points.mean(axis=0)
            gaps = np.hypot(*(centre - centres).T)
            continued |= gaps <= reach
            nearest = int(np.argmin(gaps))
            if gaps[nearest] <= reach:
                velocity = (centre - centres[nearest]) / span if span > 0 else np.zeros(2)
                origin = centres[nearest]
        out.append(Obstacle(points, velocity, last_time, forecast.stamp, origin))
    if not forecast.from_frames:
        return out
    first_time = forecast.stamp + forecast.frame_period
    return out + [Obstacle(first[i], np.zeros(2), first_time, forecast.stamp, centres[i], lost=True)
                  for i in np.flatnonzero(~continued)]


def first_frame_centres(forecast: ObstacleForecast) -> np.ndarray:
    """(N, 2) centres of the obstacles (clusters) of the forecast's first frame, in its frame."""
    first = forecast.points[0] if forecast.horizon else np.zeros((0, 2))
    return np.array([first[i].mean(axis=0) for i in clusters(first)]).reshape(-1, 2)


class ObstacleTracks:
    """Where the obstacles of the last forecasts were at their first frame, in the odometry frame, so that each
    obstacle of a new forecast can be given the velocity of its track: the chain of nearest first-frame centres back
    through them, fitted by least squares (a tracker on the predictions, as the constant-velocity predictor tracks
    camera frames). The forecast's own frames still say where it is for their second; the track says how it moves
    on after them."""

    MIN_POINTS = 3   # a velocity from fewer first frames is too noisy to move an obstacle on for seconds

    def __init__(self, length: int) -> None:
        self.history: deque[tuple[float, np.ndarray]] = deque(maxlen=length)   # (time, (N, 2) centres)

    def clear(self) -> None:
        self.history.clear()

    def rebase(self, transform: np.ndarray) -> None:
        """Express the tracks in a new frame, in which the old frame has pose `transform` (x, y, yaw)."""
        rotation = rotation_of(transform[2])
        self.history = deque(((t, p @ rotation + transform[:2]) for t, p in self.history), maxlen=self.history.maxlen)

    def velocity(self, centre: np.ndarray, time: float) -> np.ndarray | None:
        """(2,) m/s of the track that ends at `centre` at `time` (odometry frame); None while it is too short."""
        times, points = [time], [centre]
        for when, centres in reversed(self.history):
            if when >= times[-1] or len(centres) == 0:
                break
            gaps = np.hypot(*(centres - points[-1]).T)
            nearest = int(np.argmin(gaps))
            if gaps[nearest] > MAX_OBSTACLE_SPEED * (times[-1] - when) + CLUSTER_LINK:
                break
            times.append(when)
            points.append(centres[nearest])
        if len(times) < self.MIN_POINTS:
            return None
        t = np.asarray(times) - np.mean(times)
        xy = np.stack(points)
        return (t @ (xy - xy.mean(axis=0))) / float(t @ t)

    def add(self, time: float, centres: np.ndarray) -> None:
        if self.history and time <= self.history[-1][0]:
            self.history.clear()   # time went back: a track across it would be made up
        self.history.append((time, np.asarray(centres, dtype=np.float64).reshape(-1, 2)))


class ObstacleMemory:
    """Obstacles of earlier forecasts, in the odometry frame, kept while the camera cannot see them."""

    def __init__(self, timeout: float) -> None:
        self.timeout = timeout
        self.obstacles: list[Obstacle] = []

    def __len__(self) -> int:
        return len(self.obstacles)

    def clear(self) -> None:
        self.obstacles = []

    def update(self, current: list[Obstacle], stamp: float, in_view: Callable[[np.ndarray], np.ndarray],
               ) -> list[Obstacle]:
        """The remembered obstacles to add to a new forecast stamped `stamp` (all in the odometry frame): those
        not forecast for longer than the timeout are forgotten, and so are those the camera sees whole now
        (`in_view`: (M, 2) points → (M,) bool) — the new forecast says where they are, or that they are gone —
        and those that a current obstacle overlaps. Then the current obstacles join the memory."""
        kept = []
        for old in self.obstacles:
            if stamp - old.seen > self.timeout:
                continue
            where = old.at(stamp)
            if in_view(where).all():
                continue
            if any(_overlap(where, new.at(stamp)) for new in current):
                continue
            kept.append(old)
        self.obstacles = current + kept
        return kept

    def rebase(self, transform: np.ndarray) -> None:
        """Express every obstacle in a new frame, in which the old frame has pose `transform` (x, y, yaw)."""
        self.obstacles = [o.moved(transform) for o in self.obstacles]


def _overlap(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(len(a) and len(b) and np.hypot(*(a.mean(axis=0) - b.mean(axis=0))) <= 2 * CLUSTER_LINK)
