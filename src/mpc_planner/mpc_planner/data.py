"""Plain data passed between the planner's parts (no behaviour beyond small helpers).

Shapes: N samples, K horizon steps, H × W image pixels, M points. Times are seconds on the node's clock.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


@dataclass
class RobotState:
    """The velocity the robot is driving at now (the last command); the pose is the robot frame's origin."""
    v: float = 0.0   # m/s
    w: float = 0.0   # rad/s


@dataclass
class PredictedFrames:
    """One prediction, decoded: frames[k] shows the scene at stamp + (k + 1) · frame_period."""
    stamp: float
    frame_period: float
    frames: np.ndarray            # (K, H, W) uint8 grey
    latent: np.ndarray            # (C, h, w) float32, the encoder state (unused by the critics so far); (0,) if none
    model_id: str = ''
    # (K, 2) v, w the robot was planned to drive on the way to each frame, which the predictor was conditioned on
    # (Prediction.motion's planned rows): the frames are seen from the poses they reach. None: not conditioned
    planned: np.ndarray | None = None
    # (K,) bool, the frames that are not the model's but the predictor's fallback holding its newest input there
    # (Prediction.held_last): they show the scene as it is now, so no motion is read from them. None: none held
    held: np.ndarray | None = None


@dataclass
class CameraFrame:
    stamp: float
    image: np.ndarray             # (H, W) uint8 grey
    pose: np.ndarray | None = None   # (3,) the robot at stamp in the planner's start frame; None: at its origin


@dataclass
class ObstacleForecast:
    """Where obstacles will be, in the robot frame at `stamp` (or, where `pose` is given, in the robot frame where
    the robot was at `pose`): points[k] at stamp + (k + 1) · frame_period."""
    stamp: float
    frame_period: float
    points: list[np.ndarray]      # K arrays (M_k, 2): obstacle ground-contact points (x, y), m
    area_growth: np.ndarray       # (K,) ≥ 0: growth of the obstacles' apparent area relative to now
    bearing: np.ndarray           # (K,) rad: direction of the obstacles' centroid (left positive); 0 where none
    pose: np.ndarray | None = None   # (3,) the frame of the points in the planner's start frame; None: at stamp
    # seen in predicted frames, which can lose an obstacle between the first and the last (it blurs away, or leaves
    # the view); False: the first frame's obstacles moved on (an extrapolation loses nothing, a jump is its velocity)
    from_frames: bool = False

    @property
    def horizon(self) -> int:
        return len(self.points)

    @classmethod
    def empty(cls, stamp: float, frame_period: float, horizon: int) -> ObstacleForecast:
        return cls(stamp, frame_period, [np.zeros((0, 2)) for _ in range(horizon)], np.zeros(horizon),
                   np.zeros(horizon))


@dataclass
class EgoMotion:
    """Where the camera is for a prediction's frames: the robot's pose at its stamp (odometry frame) and, per
    predicted frame, its planned pose then, relative to that one (the planner's nominal plan)."""
    pose: np.ndarray              # (3,) x, y, yaw at the prediction's stamp
    future: np.ndarray            # (K, 3) at stamp + (k + 1) · frame_period, in the robot frame at the stamp


@dataclass
class ObstacleCostMap:
    """Inflated obstacle cost per future step on a square grid centred on the robot at `stamp`.

    cost[k, i, j] is the cost of the cell whose centre is (origin + (j + 0.5) · resolution,
    origin + (i + 0.5) · resolution), at stamp + (k + 1) · frame_period: 1 inside an obstacle inflated by the robot
    radius (a collision), falling below 1 across the inflation band, 0 beyond it. Outside the grid: 0.
    """
    stamp: float
    frame_period: float
    cost: np.ndarray              # (K, G, G) float32
    origin: float                 # m, lower corner of the grid in x and in y
    resolution: float             # m per cell

    @classmethod
    def zeros(cls, stamp: float, frame_period: float, layers: int, cells: int, origin: float, resolution: float
              ) -> ObstacleCostMap:
        """A free map (layers × cells × cells) to fill in: its `cost` is a view into the zero-bordered grid that
        `lookup` reads, so the map is not copied into one (a 2 MB copy per prediction at the defaults)."""
        bordered = np.zeros((layers, cells + 2, cells + 2), dtype=np.float32)
        cost_map = cls(stamp, frame_period, bordered[:, 1:-1, 1:-1], origin, resolution)
        # what the cached property would have built (a copy or pickle of the map rebuilds it, equal but apart)
        cost_map.__dict__['_bordered'] = bordered.reshape(-1)
        return cost_map

    def lookup(self, x: np.ndarray, y: np.ndarray, steps: np.ndarray) -> np.ndarray:
        """(K, N) positions and the (K,) cost-map step of each horizon step → (K, N) cost. Indices are clipped onto
        a zero border round the grid rather than masked: np.where does not vectorise and was half the cost."""
        K, G, _ = self.cost.shape
        scale, shift = np.float32(1.0 / self.resolution), np.float32(1.0 - self.origin / self.resolution)
        cell = []
        for u in (x, y):   # cell index + 1 in the bordered grid, ≥ 0, so truncation is floor
            c = u * scale
            c += shift
            np.clip(c, 0.0, G + 1.0, out=c)
            cell.append(c.astype(np.int32))
        col, flat = cell
        flat *= G + 2
        flat += col
        flat += (steps.astype(np.int32) * (G + 2) ** 2)[:, None]
        return self._bordered[flat]

    @cached_property
    def _bordered(self) -> np.ndarray:
        """The cost with a border of zero cells round each layer, flattened: (K · (G + 2)²,)."""
        K, G, _ = self.cost.shape
        bordered = np.zeros((K, G + 2, G + 2), dtype=np.float32)
        bordered[:, 1:-1, 1:-1] = self.cost
        return bordered.reshape(-1)


@dataclass
class Trajectories:
    """A batch of candidate control sequences and their rollouts, one (K, N) array per quantity, as Nav2's
    `models::Trajectories` but time-major: each step's N values are contiguous, so the per-step operations (clipping,
    integrating) and the sums over steps run as vector operations over all samples."""
    vx: np.ndarray                # (K, N) m/s applied over each step
    wz: np.ndarray                # (K, N) rad/s
    x: np.ndarray                 # (K, N) m, pose after each step
    y: np.ndarray                 # (K, N)
    yaw: np.ndarray               # (K, N) rad
    cos_yaw: np.ndarray           # (K, N) cos and sin of yaw
    sin_yaw: np.ndarray


@dataclass
class Plan:
    """The chosen control sequence and its rollout; `controls[0]` is the command for now."""
    controls: np.ndarray          # (K, 2)
    poses: np.ndarray             # (K, 3) in the robot frame
    model_dt: float
    status: str = 'ok'            # ok | goal_reached | stale | no_camera_info | warming_up | non_finite
    prediction_stamp: float | None = None   # stamp of the prediction it was planned on; None: a stop, planned on none

    @property
    def command(self) -> tuple[float, float]:
        return float(self.controls[0, 0]), float(self.controls[0, 1])

    @classmethod
    def stop(cls, horizon: int, model_dt: float, status: str) -> Plan:
        return cls(np.zeros((horizon, 2)), np.zeros((horizon, 3)), model_dt, status)
