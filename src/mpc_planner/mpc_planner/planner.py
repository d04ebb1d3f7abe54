"""The planner the node drives: predictions and camera frames in, one plan per control cycle out.

Keeps, besides the optimiser, the three things a cycle needs that no single message carries:
- where the robot has gone since the goal and the forecast were given (dead reckoning of the commands it issued;
  the stack has no odometry input yet), so both stay put in the world while the robot moves; a short trail of it
  says where the robot was at a camera frame's or a prediction's stamp;
- the watchdog: no accepted prediction stamped within `prediction_timeout` of now → stop; when the node's clock
  goes back, or a prediction is stamped more than `prediction_timeout` before the newest one, the planner takes it
  as a new stream (`restart`) instead of waiting for the old clock's time to come round again;
- the camera model (intrinsics from CameraInfo, mounting from the config).
"""
from __future__ import annotations

from collections import deque
from dataclasses import replace
from typing import Any

import numpy as np
from prom_common.camera import CameraModel

from mpc_planner.config import PlannerConfig
from mpc_planner.critics import make_critics
from mpc_planner.data import CameraFrame, ObstacleCostMap, ObstacleForecast, Plan, PredictedFrames, RobotState
from mpc_planner.errors import PredictionRejected
from mpc_planner.inputs import decode_prediction
from mpc_planner.obstacles import ObstaclePredictor, build_cost_map, make_predictor
from mpc_planner.optimizer import Optimizer, relative_pose

# Seconds of dead reckoning kept, so that a camera frame or a prediction can be put where the robot was at its stamp.
TRAIL_SECONDS = 2.0


def compose(pose: np.ndarray, v: float, w: float, dt: float) -> np.ndarray:
    """(3,) pose after driving (v, w) for dt (exact arc)."""
    x, y, yaw = pose
    if abs(w) < 1e-9:
        return np.array([x + v * dt * np.cos(yaw), y + v * dt * np.sin(yaw), yaw])
    r = v / w
    return np.array([x + r * (np.sin(yaw + w * dt) - np.sin(yaw)), y - r * (np.cos(yaw + w * dt) - np.cos(yaw)),
                     yaw + w * dt])


class MpcPlanner:
    def __init__(self, config: PlannerConfig, predictor: ObstaclePredictor | None = None) -> None:
        self.config = config
        self.predictor = predictor or make_predictor(config.obstacle_predictor, config)
        self.critics = make_critics(config.critics, config)
        self.camera: CameraModel | None = None
        self.optimizer: Optimizer | None = None
        self.state = RobotState()
        self.pose = np.zeros(3)               # dead-reckoned pose in the frame the robot started in
        # (time, pose, v, w) after each step: where the robot was and what it drove from then on
        self.trail: deque[tuple[float, np.ndarray, float, float]] = deque(
            maxlen=max(2, int(TRAIL_SECONDS * config.control_rate)))
        self.goal = self._world(np.array([config.goal_x, config.goal_y]))
        self.last_step: float | None = None
        self.prediction_stamp = -np.inf       # stamp of the newest accepted prediction
        self.forecast: ObstacleForecast | None = None
        self.cost_map: ObstacleCostMap | None = None
        self.forecast_pose = np.zeros(3)      # dead-reckoned pose of the frame the forecast is in
        self.accepted = 0
        self.rejected: dict[str, int] = {}     # per kind of check that failed
        self.clock = -np.inf                  # newest node time seen (step or prediction)
        self.restarts = 0                     # new streams taken after the clock or the stamps went back
        self.restart_reason = ''

    def reconfigure(self, config: PlannerConfig) -> None:
        """New settings (from `ros2 param set`): critics and the optimiser are rebuilt, goal, camera and forecast
        kept. The predictor's own settings are read each call; those fixed at construction are read-only."""
        self.config = config
        self.critics = make_critics(config.critics, config)
        if hasattr(self.predictor, 'config'):
            self.predictor.config = config
        if self.optimizer is not None:
            self.optimizer = Optimizer(config, self.critics, config.horizon, self.optimizer.model_dt)
        if self.camera is not None:
            self.camera = replace(self.camera, position=(config.camera_x_offset, 0.0, config.camera_height),
                                  pitch=config.camera_pitch)

    # --- inputs
    def set_camera(self, k: list[float] | np.ndarray, width: int, height: int) -> None:
        c = self.config
        self.camera = CameraModel.from_camera_info(k, width, height, position=(c.camera_x_offset, 0.0, c.camera_height),
                                                   pitch=c.camera_pitch)

    def set_goal(self, x: float, y: float) -> None:
        """A goal in the robot frame as it is now."""
        self.goal = self._world(np.array([x, y]))
        if self.optimizer is not None:
            self.optimizer.reset()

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
        if self.optimizer is None or abs(self.optimizer.model_dt - prediction.frame_period) > 1e-6:
            self.optimizer = Optimizer(self.config, self.critics, self.config.horizon, prediction.frame_period)
        self.forecast = self.predictor.forecast(prediction, self.camera)
        self.cost_map = None if self.forecast is None else build_cost_map(self.forecast, self.config)
        self.forecast_pose = self.pose_at(prediction.stamp) if self.forecast is None or self.forecast.pose is None \
            else self.forecast.pose.copy()

    # --- one control cycle
    def step(self, now: float) -> Plan:
        """Advance the dead reckoning to `now`, check the watchdog, run one MPPI cycle; the plan's command is for
        now."""
        self._follow_clock(now)
        elapsed = 0.0 if self.last_step is None else max(0.0, now - self.last_step)
        self.last_step = now
        self.pose = compose(self.pose, self.state.v, self.state.w, elapsed)
        plan = self._plan(now, elapsed)
        self.state = RobotState(*plan.command)
        self.trail.append((now, self.pose.copy(), self.state.v, self.state.w))
        if plan.status != 'ok' and self.optimizer is not None:
            self.optimizer.reset()
        return plan

    def _plan(self, now: float, elapsed: float) -> Plan:
        c = self.config
        dt = 0.1 if self.optimizer is None else self.optimizer.model_dt
        if self.camera is None:
            return Plan.stop(c.horizon, dt, 'no_camera_info')
        if self.optimizer is None or now - self.prediction_stamp > c.prediction_timeout:
            return Plan.stop(c.horizon, dt, 'stale')
        if self.forecast is None or self.cost_map is None:
            return Plan.stop(c.horizon, dt, 'warming_up')
        goal = self.goal_in_robot_frame()
        if np.hypot(*goal) <= c.goal_tolerance:
            return Plan.stop(c.horizon, dt, 'goal_reached')
        self.optimizer.shift(elapsed)
        forecast_frame = relative_pose(self.forecast_pose, self.pose)    # robot at the forecast, seen from now
        times = now + dt * np.arange(1, c.horizon + 1) - self.forecast.stamp
        steps = np.clip(np.rint(times / self.forecast.frame_period).astype(np.intp) - 1, 0, self.forecast.horizon - 1)
        return self.optimizer.optimize(self.state, goal, self.forecast, self.cost_map, forecast_frame, steps)

    def restart(self, reason: str) -> None:
        """Take a new stream (a replay or bag restarted, the clock went back): forget what was stamped on the old
        clock — the watchdog's newest prediction, the forecast, the warm start, the dead reckoning's times and the
        predictor's track — and keep the pose in the start frame and the goal in it."""
        self.restarts += 1
        self.restart_reason = reason
        self.prediction_stamp = -np.inf
        self.forecast, self.cost_map = None, None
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

    def pose_at(self, stamp: float) -> np.ndarray:
        """(3,) dead-reckoned pose at `stamp` (node clock): the last step at or before it, driven on with that
        step's command (at most `prediction_timeout` on); before the trail, its oldest pose."""
        for t, pose, v, w in reversed(self.trail):
            if t <= stamp:
                return compose(pose, v, w, min(stamp - t, self.config.prediction_timeout))
        return self.trail[0][1].copy() if self.trail else self.pose.copy()

    def goal_in_robot_frame(self) -> np.ndarray:
        return relative_pose(np.array([*self.goal, 0.0]), self.pose)[:2]

    def _world(self, xy: np.ndarray) -> np.ndarray:
        c, s = np.cos(self.pose[2]), np.sin(self.pose[2])
        return self.pose[:2] + np.array([c * xy[0] - s * xy[1], s * xy[0] + c * xy[1]])
