"""The planner the node drives: odometry, predictions and camera frames in, one plan per control cycle out.

Keeps what a cycle needs that no single message carries: where the robot is (odometry; dead reckoning of its own
commands while none arrives), and a short trail of it to place a frame or a prediction at its stamp; the goal and
the obstacles of earlier forecasts in the odometry frame (`ObstacleMemory`); the watchdog (no accepted prediction
within `prediction_timeout` → stop; a clock or stamps that go back start a new stream); the camera model.
"""
from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np
from prom_common.camera import CameraModel
from prom_common.floor_warp import future_poses, plan_velocities

from mpc_planner.config import PlannerConfig
from mpc_planner.critics import make_critics
from mpc_planner.data import (
    CameraFrame,
    EgoMotion,
    ObstacleCostMap,
    ObstacleForecast,
    Plan,
    PredictedFrames,
    RobotState,
)
from mpc_planner.errors import PredictionRejected
from mpc_planner.inputs import decode_prediction
from mpc_planner.memory import (
    Obstacle,
    ObstacleMemory,
    ObstacleTracks,
    first_frame_centres,
    obstacles_of,
    rotation_of,
)
from mpc_planner.obstacles import ObstaclePredictor, build_cost_map, make_predictor
from mpc_planner.optimizer import Optimizer, relative_pose, to_frame
from mpc_planner.route import RoutePlanner

# Seconds of poses kept, so that a camera frame or a prediction can be put where the robot was at its stamp.
TRAIL_SECONDS = 2.0
GOAL_UNCHANGED = 0.01   # m: a goal this close to the current one is the same goal
OBSTACLE_MARGIN = 1.5   # m beyond the cost map from which an obstacle is still followed (it may come into it)
TRACK_FORECASTS = 5     # forecasts whose first frames a tracked obstacle velocity is fitted over (0.5 s at 10 Hz)
# A pose or goal farther than this from the origin, or odometry faster than MAX_SPEED (m/s, rad/s), is a broken
# message: taken, it would put the goal or the robot ~1e38 m away, where the optimizer's float32 overflows.
MAX_RANGE = 1e6
MAX_SPEED = 100.0


def compose(pose: np.ndarray, v: float, w: float, dt: float) -> np.ndarray:
    """(3,) pose after driving (v, w) for dt (exact arc)."""
    x, y, yaw = pose
    if abs(w) < 1e-9:
        return np.array([x + v * dt * np.cos(yaw), y + v * dt * np.sin(yaw), yaw])
    r = v / w
    return np.array([x + r * (np.sin(yaw + w * dt) - np.sin(yaw)), y - r * (np.cos(yaw + w * dt) - np.cos(yaw)),
                     yaw + w * dt])


def transform_between(pose_new: np.ndarray, pose_old: np.ndarray) -> np.ndarray:
    """(3,) pose of the old frame in the new one, given one robot pose expressed in both."""
    yaw = pose_new[2] - pose_old[2]
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([pose_new[0] - (c * pose_old[0] - s * pose_old[1]),
                     pose_new[1] - (s * pose_old[0] + c * pose_old[1]), yaw])


def apply(transform: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """(3,) pose in the frame whose pose in the new one is `transform`, expressed in the new frame."""
    c, s = np.cos(transform[2]), np.sin(transform[2])
    return np.array([transform[0] + c * pose[0] - s * pose[1], transform[1] + s * pose[0] + c * pose[1],
                     pose[2] + transform[2]])


class MpcPlanner:
    def __init__(self, config: PlannerConfig, predictor: ObstaclePredictor | None = None) -> None:
        self.config = config
        self.predictor = predictor or make_predictor(config.obstacle_predictor, config)
        self.critics = make_critics(config)
        self.camera: CameraModel | None = None
        self.optimizer: Optimizer | None = None
        self.state = RobotState()             # the last command (open loop, as Nav2's velocity smoother)
        # The world frame is the odometry frame once odometry has arrived; before that, the frame the robot started
        # in (dead reckoning), re-expressed in the odometry frame when the first odometry comes.
        self.pose = np.zeros(3)
        self.odometry: tuple[float, np.ndarray, float, float] | None = None   # newest (stamp, pose, v, w)
        self.odometry_frame_known = False
        # (time, pose, v, w): where the robot was and what it drove from then on (odometry, or the commands)
        self.trail: deque[tuple[float, np.ndarray, float, float]] = deque(
            maxlen=max(2, int(TRAIL_SECONDS * max(config.control_rate, 50.0))))
        self.goal = self._world(np.array([config.goal_x, config.goal_y]))
        self.path_start = self.pose[:2].copy()   # world: where the robot was when it got the goal
        self.pending_odom_goal: np.ndarray | None = None
        self.last_step: float | None = None
        self.prediction_stamp = -np.inf       # stamp of the newest accepted prediction
        self.forecast: ObstacleForecast | None = None
        # the forecast over the prediction's whole horizon as the cost map has it: the forecast's own frames, then
        # its obstacles moved on (for one that ends early: the model's frames up to one the predictor held)
        self.believed: ObstacleForecast | None = None
        self.remembered: list[Obstacle] = []  # out-of-view obstacles added to the newest forecast (world frame)
        self.memory = ObstacleMemory(config.memory_timeout)
        self.tracks = ObstacleTracks(TRACK_FORECASTS)
        self.cost_map: ObstacleCostMap | None = None
        self.route = RoutePlanner(config.path_max_occupancy, config.detour_lookahead, config.robot_radius)
        self.detour: tuple[int, np.ndarray | None] | None = None   # (id of the cost map, world carrot or None)
        self.blocked_since: float | None = None   # when the path was first blocked now, in this spell (detour_patience)
        self.forecast_pose = np.zeros(3)      # world pose of the frame the forecast is in
        self.accepted = 0
        self.conditioned = 0                  # accepted predictions conditioned on the robot's planned motion
        self.rejected: dict[str, int] = {}     # per kind of check that failed
        self.clock = -np.inf                  # newest node time seen (step or prediction)
        self.restarts = 0                     # new streams taken after the clock or the stamps went back
        self.restart_reason = ''

    def reconfigure(self, config: PlannerConfig) -> None:
        """New settings (from `ros2 param set`): critics and the optimiser are rebuilt, goal, camera and forecast
        kept. The predictor's own settings are read each call; those fixed at construction are read-only."""
        self.config = config
        self.critics = make_critics(config)
        self.memory.timeout = config.memory_timeout
        self.route = RoutePlanner(config.path_max_occupancy, config.detour_lookahead, config.robot_radius)
        self.detour, self.blocked_since = None, None
        if hasattr(self.predictor, 'config'):
            self.predictor.config = config
        if self.optimizer is not None:
            self.optimizer = Optimizer(config, self.critics.values(), config.time_steps, config.model_dt)
        if self.camera is not None:
            self.camera = replace(self.camera, position=(config.camera_x_offset, 0.0, config.camera_height),
                                  pitch=config.camera_pitch)

    # --- inputs
    def set_camera(self, k: list[float] | tuple[float, ...] | np.ndarray, width: int, height: int) -> None:
        c = self.config
        self.camera = CameraModel.from_camera_info(k, width, height, position=(c.camera_x_offset, 0.0, c.camera_height),
                                                   pitch=c.camera_pitch)

    def set_goal(self, x: float, y: float) -> bool:
        """A goal in the robot frame as it is now; whether it is a new one (ValueError: not a usable goal)."""
        _check_position(x, y, 'goal')
        self.pending_odom_goal = None
        return self._new_goal(self._world(np.array([x, y])))

    def set_goal_in_odometry_frame(self, x: float, y: float) -> bool:
        """A goal in the odometry frame, kept until the first odometry says where that frame is; whether it is a
        new one (ValueError: not a usable goal)."""
        _check_position(x, y, 'goal')
        goal = np.array([x, y], dtype=np.float64)
        if not self.odometry_frame_known:
            new = self.pending_odom_goal is None or np.hypot(*(goal - self.pending_odom_goal)) > GOAL_UNCHANGED
            self.pending_odom_goal = goal
            return new
        return self._new_goal(goal)

    def _new_goal(self, world: np.ndarray) -> bool:
        """A goal (world frame) sent again unchanged, as a simulator or a mission node may each cycle, keeps the
        plan and the path it started on; a new one starts both afresh."""
        if np.hypot(*(world - self.goal)) <= GOAL_UNCHANGED:
            return False
        self.goal = world
        self.path_start = self.pose[:2].copy()
        self.blocked_since = None   # a new path: not blocked yet
        if self.optimizer is not None:
            self.optimizer.reset()
        return True

    def on_odometry(self, stamp: float, pose: np.ndarray | tuple[float, float, float], v: float, w: float) -> None:
        """The robot's pose in the odometry frame and its measured velocity at `stamp` (node clock)."""
        pose = np.asarray(pose, dtype=np.float64)
        if not np.isfinite(pose).all() or not (np.isfinite(v) and np.isfinite(w)):
            raise ValueError('odometry with NaN/inf')
        _check_position(pose[0], pose[1], 'odometry')
        if max(abs(v), abs(w)) > MAX_SPEED:
            raise ValueError(f'odometry at {v:g} m/s, {w:g} rad/s: faster than {MAX_SPEED:g}')
        if self.odometry is not None and stamp < self.odometry[0]:
            if self.odometry[0] - stamp <= self.config.odom_timeout:
                return   # reordered delivery: the newer one is already in
            self.trail.clear()   # a new stream of odometry (a bag or simulator restarted)
        if not self.odometry_frame_known:
            # The start frame (dead reckoning) becomes the odometry frame: everything kept in it moves over.
            self._rebase(transform_between(pose, self.pose_at(stamp)))
            self.odometry_frame_known = True
            if self.pending_odom_goal is not None:
                self.goal, self.pending_odom_goal = self.pending_odom_goal, None
                self.path_start = self.pose[:2].copy()
        self.odometry = (stamp, pose, float(v), float(w))
        self.trail.append((stamp, pose.copy(), float(v), float(w)))

    def pose_source(self, now: float) -> str:
        """'odometry' while odometry is fresh (within odom_timeout of now), else 'dead_reckoning'."""
        fresh = self.odometry is not None and now - self.odometry[0] <= self.config.odom_timeout
        return 'odometry' if fresh else 'dead_reckoning'

    def observe(self, frame: CameraFrame) -> None:
        """A camera frame, handed to the predictor with where the robot was at its stamp."""
        self.predictor.observe(replace(frame, pose=self.pose_at(frame.stamp)), self.camera)

    def on_prediction_message(self, msg: Any, now: float) -> None:
        """A prom_msgs/Prediction as it arrives: decoded, checked, counted (PredictionRejected says why not)."""
        try:
            self.on_prediction(decode_prediction(msg, self.config), now)
        except PredictionRejected as e:
            self.rejected[e.kind] = self.rejected.get(e.kind, 0) + 1
            raise

    def on_prediction(self, prediction: PredictedFrames, now: float) -> None:
        """Accept a decoded prediction (raises PredictionRejected when it cannot be used)."""
        if prediction.stamp > now + self.config.prediction_timeout:
            raise PredictionRejected(f'stamped {prediction.stamp - now:.3f} s in the future: do the predictor and '
                                     'the planner use the same clock (use_sim_time)?', 'stamp')
        self._follow_clock(now)
        if prediction.stamp < self.prediction_stamp - self.config.prediction_timeout:
            self.restart(f'prediction stamped {self.prediction_stamp - prediction.stamp:.3f} s before the newest '
                         'one (the predictor or its source restarted)')
        if prediction.stamp <= self.prediction_stamp:
            return   # older than what we have (reordered delivery): nothing new
        if self.camera is None:
            return   # nothing can be put on the floor yet; the watchdog keeps the robot stopped
        self.accepted += 1
        self.prediction_stamp = prediction.stamp
        if self.optimizer is None:
            c = self.config
            self.optimizer = Optimizer(c, self.critics.values(), c.time_steps, c.model_dt)
        if prediction.planned is not None:   # the frames are seen from where the plan they were made for goes
            self.conditioned += 1
            future = future_poses(prediction.planned, prediction.frame_period)
        else:
            future = self._planned_poses(prediction.stamp, prediction.frame_period, len(prediction.frames))
        ego = EgoMotion(self.pose_at(prediction.stamp), future)
        self.forecast = self.predictor.forecast(prediction, self.camera, ego)
        if self.forecast is None:
            self.believed, self.cost_map = None, None
            return
        self.forecast_pose = self.pose_at(prediction.stamp) if self.forecast.pose is None \
            else self.forecast.pose.copy()
        self.cost_map = self._cost_map(self.forecast)

    def _planned_poses(self, stamp: float, frame_period: float, n: int) -> np.ndarray:
        """(n, 3) where the nominal plan (the warm start of the last cycle) puts the robot at stamp + (k + 1) ·
        frame_period, relative to its pose at the stamp; standing still before the first plan."""
        if self.optimizer is None or self.last_step is None:
            return np.zeros((n, 3))
        controls = np.column_stack([self.optimizer.vx, self.optimizer.wz])
        return future_poses(plan_velocities(controls, self.config.model_dt, stamp - self.last_step, frame_period, n),
                            frame_period)

    def _cost_map(self, forecast: ObstacleForecast) -> ObstacleCostMap:
        """Cost layers from the forecast's stamp over the whole plan (and the watchdog's grace): the forecast's own
        frames, then its obstacles moved on (or held), plus the remembered ones out of view, in its frame."""
        c = self.config
        layers = int(np.ceil((c.time_steps * c.model_dt + c.prediction_timeout) / forecast.frame_period)) + 1
        reach = 0.5 * c.costmap_size + OBSTACLE_MARGIN   # farther obstacles cannot reach the plan's cost map
        current = [o for o in obstacles_of(forecast) if np.hypot(*o.points.mean(axis=0)) <= reach]
        to_world, from_world = self.forecast_pose, relative_pose(np.zeros(3), self.forecast_pose)
        as_forecast = [o.moved(to_world) for o in current]   # moved as the forecast moves them
        if c.obstacle_extrapolation == 'tracked':
            self._track(forecast, current, to_world)
        # the memory believes the forecast's own motion of an obstacle it has to its last frame, the track (when
        # tracked) of one its frames lost, and of every one in a forecast cut short before a held frame: a motion
        # over its few own frames (0.1 s for two) is too short to move an obstacle on for seconds, one frame has none
        own_motion = forecast.horizon >= c.horizon
        kept = [mine if own_motion and not o.lost else o.moved(to_world)
                for o, mine in zip(current, as_forecast, strict=True)]
        self.remembered = [] if c.memory_timeout <= 0 else self.memory.update(
            kept, forecast.stamp, self._sees_from(self.forecast_pose))
        remembered = [o.moved(from_world) for o in self.remembered]   # in the forecast's frame
        extrapolate = c.obstacle_extrapolation != 'hold'
        lost = [o for o in current if o.lost]   # the frames lost them: in the frames' own layers too
        points, believed = [], []
        for k in range(max(layers, forecast.horizon, c.horizon)):
            t = forecast.stamp + (k + 1) * forecast.frame_period
            if k < forecast.horizon:   # the forecast's own frame, and what its frames lost
                seen = forecast.points[k]
                own = [seen, *(o.at(t, extrapolate) for o in lost)]
            else:                      # past it: its obstacles moved on
                seen = np.concatenate([np.zeros((0, 2)), *(o.at(t, extrapolate) for o in current)])
                own = [seen]
            points.append(np.concatenate([np.zeros((0, 2)), *own, *(o.at(t, extrapolate) for o in remembered)]))
            believed.append(seen)
        self.believed = replace(forecast, points=believed[:max(forecast.horizon, c.horizon)],
                                area_growth=_padded(forecast.area_growth, c.horizon),
                                bearing=_padded(forecast.bearing, c.horizon))
        return build_cost_map(points, forecast.stamp, forecast.frame_period, c)

    def _track(self, forecast: ObstacleForecast, current: list[Obstacle], to_world: np.ndarray) -> None:
        """Give each current obstacle (forecast frame) the velocity of its track through the last forecasts' first
        frames where that track is long enough, and put it where that track has it at the forecast's end (from its
        first-frame position: a prediction that under-moves it would leave it behind); then add this forecast's
        first frame to the tracks."""
        time = forecast.stamp + forecast.frame_period
        rotation = rotation_of(to_world[2])                       # row vectors, forecast frame → odometry frame
        for obstacle in current:
            if obstacle.origin is None:
                continue
            velocity = self.tracks.velocity(obstacle.origin @ rotation + to_world[:2], time)
            if velocity is not None:
                obstacle.velocity = velocity @ rotation.T            # back into the forecast's frame
                # and where the track puts it at the forecast's end, from where the first frame has it
                obstacle.points = obstacle.points - obstacle.points.mean(axis=0) + obstacle.origin \
                    + obstacle.velocity * (obstacle.time - time)
        self.tracks.add(time, first_frame_centres(forecast) @ rotation + to_world[:2])

    def _sees_from(self, pose: np.ndarray) -> Callable[[np.ndarray], np.ndarray]:
        """(M, 2) world points → (M,) whether the camera, with the robot at `pose`, sees that spot of the floor
        (within the cost map's reach)."""
        camera = self.camera
        assert camera is not None
        reach = 0.5 * self.config.costmap_size

        def sees(points: np.ndarray) -> np.ndarray:
            x, y, _ = to_frame(points[:, 0], points[:, 1], np.zeros(len(points)), pose)
            uv = camera.floor_to_pixel(np.column_stack([x, y]))
            with np.errstate(invalid='ignore'):
                inside = (uv[:, 0] >= 0) & (uv[:, 0] < camera.width) & (uv[:, 1] >= 0) & (uv[:, 1] < camera.height)
            return inside & (np.hypot(x, y) <= reach)
        return sees

    # --- one control cycle
    def step(self, now: float) -> Plan:
        """Bring the pose to `now` (odometry, else dead reckoning), check the watchdog, run one MPPI cycle; the
        plan's command is for now."""
        self._follow_clock(now)
        elapsed = 0.0 if self.last_step is None else max(0.0, now - self.last_step)
        self.last_step = now
        odometry = self.pose_source(now) == 'odometry'
        if odometry:
            assert self.odometry is not None
            stamp, pose, v, w = self.odometry
            self.pose = compose(pose, v, w, max(0.0, now - stamp))
        else:
            self.pose = compose(self.pose, self.state.v, self.state.w, elapsed)
        plan = self._plan(now, elapsed)
        if not np.isfinite(plan.controls).all():   # never a NaN/inf command to a robot, whatever went in
            plan = Plan.stop(self.config.time_steps, self.config.model_dt, 'non_finite')
        self.state = RobotState(*plan.command)
        if not odometry:
            self.trail.append((now, self.pose.copy(), self.state.v, self.state.w))
        if plan.status != 'ok' and self.optimizer is not None:
            self.optimizer.reset()
        return plan

    def _plan(self, now: float, elapsed: float) -> Plan:
        c = self.config
        if self.camera is None:
            return Plan.stop(c.time_steps, c.model_dt, 'no_camera_info')
        if self.optimizer is None or now - self.prediction_stamp > c.prediction_timeout:
            self.blocked_since = None   # patience counts on fresh cost maps only
            return Plan.stop(c.time_steps, c.model_dt, 'stale')
        if self.forecast is None or self.cost_map is None:
            return Plan.stop(c.time_steps, c.model_dt, 'warming_up')
        goal = self.goal_in_robot_frame()
        if np.hypot(*goal) <= c.goal_tolerance:
            return Plan.stop(c.time_steps, c.model_dt, 'goal_reached')
        self.optimizer.shift(elapsed)
        forecast_frame = relative_pose(self.forecast_pose, self.pose)    # robot at the forecast, seen from now
        times = now + c.model_dt * np.arange(1, c.time_steps + 1) - self.forecast.stamp
        steps = np.clip(np.rint(times / self.forecast.frame_period).astype(np.intp) - 1, 0,
                        self.cost_map.cost.shape[0] - 1)
        path_start = relative_pose(np.array([*self.path_start, 0.0]), self.pose)[:2]
        carrot = self._detour(goal, forecast_frame, (int(steps[0]), int(steps[-1])), now)
        if carrot is not None:   # steer along the route round what blocks the path: to its carrot, aligned with it
            goal, path_start = carrot, np.zeros(2)
        plan = self.optimizer.optimize(self.state, goal, self.forecast, self.cost_map, forecast_frame, steps,
                                       path_start)
        return replace(plan, prediction_stamp=self.prediction_stamp)

    def _detour(self, goal: np.ndarray, forecast_frame: np.ndarray, layers: tuple[int, int], now: float
                ) -> np.ndarray | None:
        """The carrot of the route round, robot frame now, while the straight path to the goal is blocked (now
        and at the plan's end, or now for `detour_patience`); else None. The route is planned once per cost map and
        kept in the world frame."""
        assert self.cost_map is not None
        patience, start = self.config.detour_patience, np.zeros(2)
        if patience <= 0 or not self.route.blocked(self.cost_map, forecast_frame, start, goal, (layers[0], layers[0])):
            self.blocked_since = None
        elif self.blocked_since is None:
            self.blocked_since = now
        waited = self.blocked_since is not None and now - self.blocked_since >= patience
        if not (waited or self.route.blocked(self.cost_map, forecast_frame, start, goal, layers)):
            self.detour = None
            return None
        if self.detour is None or self.detour[0] != id(self.cost_map):
            carrot = self.route.carrot(self.cost_map, forecast_frame, goal, layers)
            self.detour = (id(self.cost_map), None if carrot is None else self._world(carrot))
        world = self.detour[1]
        return None if world is None else relative_pose(np.array([*world, 0.0]), self.pose)[:2]

    def restart(self, reason: str) -> None:
        """Take a new stream (a replay or bag restarted, the clock went back): forget what was stamped on the old
        clock — the watchdog's newest prediction, the forecast and the memory, the warm start, the pose trail's
        times, the odometry and the predictor's track — and keep the pose and the goal in the world frame."""
        self.restarts += 1
        self.restart_reason = reason
        self.prediction_stamp = -np.inf
        self.forecast, self.believed, self.cost_map = None, None, None
        self.blocked_since = None
        self.memory.clear()
        self.tracks.clear()
        self.remembered = []
        self.odometry = None
        self.last_step = None
        self.trail.clear()
        self.state = RobotState()
        if self.optimizer is not None:
            self.optimizer.reset()
        reset = getattr(self.predictor, 'reset', None)
        if callable(reset):
            reset()

    def _follow_clock(self, now: float) -> None:
        if now < self.clock:
            self.restart(f'the clock went back {self.clock - now:.3f} s (a replay or bag restarted?)')
        self.clock = now

    def _rebase(self, transform: np.ndarray) -> None:
        """Re-express everything kept in the world frame in a new one, in which the old has pose `transform`."""
        self.pose = apply(transform, self.pose)
        self.goal = apply(transform, np.array([*self.goal, 0.0]))[:2]
        self.path_start = apply(transform, np.array([*self.path_start, 0.0]))[:2]
        self.forecast_pose = apply(transform, self.forecast_pose)
        self.trail = deque(((t, apply(transform, p), v, w) for t, p, v, w in self.trail), maxlen=self.trail.maxlen)
        self.memory.rebase(transform)
        self.tracks.rebase(transform)
        rebase = getattr(self.predictor, 'rebase', None)
        if callable(rebase):
            rebase(transform)

    def pose_at(self, stamp: float) -> np.ndarray:
        """(3,) world pose at `stamp` (node clock): the last trail entry at or before it, driven on with its
        velocity (at most `prediction_timeout` on); before the trail, its oldest pose."""
        for t, pose, v, w in reversed(self.trail):
            if t <= stamp:
                return compose(pose, v, w, min(stamp - t, self.config.prediction_timeout))
        return self.trail[0][1].copy() if self.trail else self.pose.copy()

    def goal_in_robot_frame(self) -> np.ndarray:
        return relative_pose(np.array([*self.goal, 0.0]), self.pose)[:2]

    def _world(self, xy: np.ndarray) -> np.ndarray:
        c, s = np.cos(self.pose[2]), np.sin(self.pose[2])
        return self.pose[:2] + np.array([c * xy[0] - s * xy[1], s * xy[0] + c * xy[1]])


def _padded(values: np.ndarray, n: int) -> np.ndarray:
    """Per-frame values continued to n frames with the last one (past a forecast's end the critics read its last)."""
    return np.pad(values, (0, max(0, n - len(values))), mode='edge') if len(values) else np.zeros(n)


def _check_position(x: float, y: float, what: str) -> None:
    if not (np.isfinite(x) and np.isfinite(y)):
        raise ValueError(f'{what} with NaN/inf')
    if max(abs(x), abs(y)) > MAX_RANGE:
        raise ValueError(f'{what} at ({x:g}, {y:g}): farther than {MAX_RANGE:g} m from the origin')
