"""Policies of the closed-loop benchmark: one MpcPlanner configuration, fed from different obstacle sources.

Every MPC policy gets a prediction on the same cadence (one per model tick once n_in frames are buffered) and the
same wheel odometry the prom_sim node publishes, so only where the obstacles come from differs:
`prom_net` (the network's frames, as the node publishes them: through the node's core, `OnlinePredictor`, with its
self-evaluation and its fallback to copy-last), `prom_net_ego` (an ego-motion-aware network's frames, through the same
core: its `EgoConditioning` is told the odometry, the camera's intrinsics and the planner's nominal plan, as the
node's subscriptions tell it), `optical_flow` (the camera frames extrapolated by flow: the node's
`backend:=optical_flow`, through the same core), `constant_velocity` and `reactive` (blob in the camera
frames, moved on or held), `oracle` (the crossers' true future), `oracle_in_view` (the same for crossers the camera
sees now), `blind` (no obstacle critics); `straight` ignores everything.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace
from types import MappingProxyType
from typing import Any, Protocol

import numpy as np
from mpc_planner.config import PlannerConfig
from mpc_planner.data import CameraFrame, ObstacleForecast, PredictedFrames
from mpc_planner.obstacles import ObstaclePredictor, OraclePredictor, make_predictor
from mpc_planner.optimizer import relative_pose
from mpc_planner.planner import MpcPlanner, apply, transform_between
from prom_common.errors import ConfigError
from prom_predictor.config import PredictorConfig
from prom_predictor.filmstrip import to_mono8
from prom_predictor.inference import Backend, load_backend, model_free_card
from prom_predictor.model_card import ModelCard
from prom_predictor.predictor import OnlinePredictor, Problem
from prom_predictor.stream import FrameStream, decode_image, to_model_input
from prom_sim.env import SimEnv, SimEnvConfig
from prom_sim.robot import BASE_RADIUS
from prom_sim.scenarios import in_view

STRAIGHT_SPEED = 0.25  # m/s, the speed the crossers are timed against
BLIND_CRITICS = ['goal', 'smoothness', 'prefer_forward']
ORACLES = ('oracle', 'oracle_in_view')
FRAME_SOURCES = ('prom_net', 'prom_net_ego', 'optical_flow')   # obstacles from predicted frames
POLICIES = ('mpc_prom_net', 'mpc_prom_net_ego', 'mpc_optical_flow', 'mpc_constant_velocity', 'mpc_reactive',
            'mpc_oracle_in_view', 'mpc_oracle', 'mpc_blind', 'straight')


class Policy(Protocol):
    name: str

    def reset(self, env: SimEnv, info: dict[str, Any]) -> None:
        """A new episode has started (info from env.reset)."""

    def act(self, env: SimEnv, obs: np.ndarray, info: dict[str, Any]) -> tuple[float, float]:
        """(v m/s, omega rad/s) for the next control period, from the newest frame (and, for the oracle, env)."""


def steer_to_goal(info: dict[str, Any]) -> float:
    x, y, yaw = info['ego_pose']
    gx, gy = info['goal']
    error = math.atan2(gy - y, gx - x) - yaw
    return float(np.clip(2.0 * math.atan2(math.sin(error), math.cos(error)), -1.5, 1.5))


class StraightPolicy:
    name = 'straight'

    def reset(self, env: SimEnv, info: dict[str, Any]) -> None:
        pass

    def act(self, env: SimEnv, obs: np.ndarray, info: dict[str, Any]) -> tuple[float, float]:
        return STRAIGHT_SPEED, steer_to_goal(info)


def planner_config(card: ModelCard, env_config: SimEnvConfig, without_critics: tuple[str, ...] = (),
                   planner: Mapping[str, Any] = MappingProxyType({})) -> PlannerConfig:
    """The node's planner settings (PlannerConfig defaults), with the model's contract and the simulated robot's
    speed limits: the same for every MPC policy (an ablation may leave critics out, or change other fields:
    `planner`, PlannerConfig field → value)."""
    config = PlannerConfig(horizon=card.n_out, latent_shape=list(card.latent_shape),
                           frame_encoding='mono8' if card.channels == 1 else 'rgb8', vx_max=env_config.v_max,
                           wz_max=min(PlannerConfig().wz_max, env_config.omega_max), **planner)
    return replace(config, critics=[c for c in config.critics if c not in without_critics])


class MpcPolicy:
    """MpcPlanner in the loop, fed one prediction per model tick and the wheel odometry every control step."""

    def __init__(self, obstacles: str, card: ModelCard, backend: Backend | None, env_config: SimEnvConfig,
                 without_critics: tuple[str, ...] = (), ego: tuple[ModelCard, Backend] | None = None,
                 fallback: bool = True, planner: Mapping[str, Any] = MappingProxyType({})) -> None:
        self.name = f'mpc_{obstacles}'
        self.obstacles = obstacles
        self.card = card
        self.backend = backend
        # reactive is what a planner without prediction does: its obstacles are held, whatever the extrapolation
        self.settings = planner_config(card, env_config, without_critics,
                                       {**planner, 'obstacle_extrapolation': 'hold'} if obstacles == 'reactive'
                                       else planner)
        if obstacles == 'blind':
            self.settings = replace(self.settings, critics=BLIND_CRITICS)
        if obstacles == 'prom_net' and backend is None:
            raise ConfigError('mpc_prom_net needs an inference backend')
        if obstacles == 'prom_net_ego' and ego is None:
            raise ConfigError('mpc_prom_net_ego needs an ego-motion-aware model (--ego-model)')
        if ego is not None and (ego[0].n_out, ego[0].frame_period) != (card.n_out, card.frame_period):
            raise ConfigError(f'--ego-model: {ego[0].id} predicts {ego[0].n_out} frames {ego[0].frame_period:g} s '
                              f'apart, the planner is set for {card.n_out} at {card.frame_period:g} s ({card.id})')
        self.online: OnlinePredictor | None = None   # the frame sources: the node's core, new each episode
        self.fallback = fallback                      # its fallback_to_copy_last
        self.frame_backend: tuple[ModelCard, Backend] | None = None
        if obstacles == 'optical_flow':
            free = model_free_card('optical_flow', card.n_in, card.n_out, card.frame_period, card.width, card.height,
                                   card.channels)
            self.frame_backend = (free, load_backend('optical_flow', free, 1))
        elif obstacles == 'prom_net' and backend is not None:
            self.frame_backend = (card, backend)
        elif obstacles == 'prom_net_ego':
            self.frame_backend = ego
        self.planner = MpcPlanner(self.settings)
        self.stream = FrameStream(card.n_in, card.frame_period, PredictorConfig().max_gap)
        self.blank = np.zeros((card.n_out, card.height, card.width), np.uint8)   # (K, H, W) for timing-only
        self.latent = np.zeros(card.latent_shape, np.float32)
        self.forecast_log: list[tuple[float, np.ndarray, ObstacleForecast]] = []
        self.held_last: list[np.ndarray] = []   # per prediction, the horizons the fallback held (OnlinePredictor)

    def reset(self, env: SimEnv, info: dict[str, Any]) -> None:
        gx, gy = info['goal']   # world frame = the ego's start frame (it starts at the origin facing +x)
        cam = env.camera        # the planner's camera mounting is the simulated one (0.3 m high, 8° down)
        config = replace(self.settings, goal_x=float(gx), goal_y=float(gy), camera_height=cam.position[2],
                         camera_pitch=cam.pitch, camera_x_offset=cam.position[0])
        predictor: ObstaclePredictor
        if self.obstacles in ORACLES + ('blind',):
            predictor = OraclePredictor(config)
        elif self.obstacles in FRAME_SOURCES:
            predictor = make_predictor('prom_net', config)   # the same conversion of frames into obstacles
        else:
            predictor = make_predictor(self.obstacles, config)
        self.planner = MpcPlanner(config, predictor)
        self.planner.set_camera(cam.K, cam.width, cam.height)
        self.stream.reset()
        if self.frame_backend is not None:   # the node's parameters for prom_sim's camera, and its camera_info
            settings = PredictorConfig(camera_height=cam.position[2], camera_pitch=cam.pitch,
                                       camera_x_offset=cam.position[0], fallback_to_copy_last=self.fallback)
            self.online = OnlinePredictor(settings, *self.frame_backend)
            self.online.conditioning.on_camera_info(np.asarray(cam.K).ravel().tolist(), cam.width, cam.height)
        self.forecast_log, self.held_last = [], []

    def act(self, env: SimEnv, obs: np.ndarray, info: dict[str, Any]) -> tuple[float, float]:
        card, now = self.card, float(info['time'])
        odometry = np.asarray(info['odometry'], dtype=np.float64)   # (x, y, yaw, v, w), as prom_sim publishes it
        self.planner.on_odometry(now, odometry[:3], float(odometry[3]), float(odometry[4]))
        h, w = obs.shape[:2]
        if self.online is not None:   # the node's core: resampling, conditioning, inference, self-evaluation, fallback
            self.online.conditioning.on_odometry(round(now * 1e9), float(odometry[3]), float(odometry[4]))
            self.online.on_image('rgb8', h, w, w * 3, obs.tobytes(), False, round(now * 1e9), 'camera', now)
            window = self.online.mailbox.take(timeout=0)
        else:
            image = decode_image('rgb8', h, w, w * 3, obs.tobytes())                      # (H, W, 3) in [0, 1]
            frame = to_model_input(image, card.channels, card.height, card.width)         # (C, h, w)
            window = self.stream.push(round(now * 1e9), frame).window
            if self.obstacles in ('constant_velocity', 'reactive'):   # the frames the network sees, as mono8
                self.planner.observe(CameraFrame(now, to_mono8(frame[None])[0]))
        if window is not None:
            stamp = window.stamp_ns / 1e9
            if self.online is not None:
                result = self.online.infer(window)
                if isinstance(result, Problem):
                    raise RuntimeError(result.text)
                predicted, latent, conditions = result
                sent, held = self.online.fallback(window, predicted, conditions)
                self.held_last.append(held)
                self.online.published(window, predicted, now)
                if problem := self.online.self_evaluate():   # as the node scores between windows (the fallback's data)
                    raise RuntimeError(problem.text)
                frames, latent_state = to_mono8(sent[0]), latent[0] if latent.size else self.latent
                # the planned rows of the motion it was conditioned on, as the planner reads Prediction.motion
                planned = None if conditions.motion is None else \
                    np.asarray(conditions.motion[0, -card.n_out:], dtype=np.float64)
            else:
                frames, latent_state, planned, held = self.blank, self.latent, None, None
                if self.obstacles in ORACLES:
                    self._set_oracle_future(env, info, in_view_only=self.obstacles == 'oracle_in_view')
            model_id = card.id if self.frame_backend is None else self.frame_backend[0].id
            self.planner.on_prediction(PredictedFrames(stamp, card.frame_period, frames, latent_state, model_id,
                                                       planned, held), now)
            if self.planner.believed is not None and self.obstacles != 'blind':
                # the points are in the robot frame at forecast_pose (odometry frame); put that pose in the world
                to_world = transform_between(np.asarray(info['ego_pose'], dtype=np.float64), self.planner.pose_at(now))
                self.forecast_log.append((stamp, apply(to_world, self.planner.forecast_pose), self.planner.believed))
        plan = self.planner.step(now)
        if self.online is not None:   # the planner node's mpc/velocity_plan, stamped with the cycle's time
            v, w = plan.controls.T.tolist()
            self.online.conditioning.on_plan(round(now * 1e9), plan.model_dt, v, w)
        return plan.command

    def _set_oracle_future(self, env: SimEnv, info: dict[str, Any], in_view_only: bool) -> None:
        """Crossers' true poses at stamp + k·frame_period, k = 1..K, in the ego frame now (what a perfect
        predictor would report); with `in_view_only`, only those the camera sees now."""
        future = env.future_poses(self.card.n_out, period=self.card.frame_period)       # (M, K, 3) world
        ego = np.asarray(info['ego_pose'], dtype=np.float64)
        if in_view_only:
            half_fov = math.radians(env.camera.hfov_deg) / 2
            future = future[[in_view(relative_pose(p, ego)[:2], half_fov) for p in info['crosser_poses']]]
        centres = np.stack([[relative_pose(p, ego)[:2] for p in crosser] for crosser in future], axis=1) \
            if len(future) else np.zeros((self.card.n_out, 0, 2))                        # (K, M, 2)
        assert isinstance(self.planner.predictor, OraclePredictor)
        self.planner.predictor.set_future(centres, np.full(len(future), BASE_RADIUS))


def make_policy(name: str, card: ModelCard, backend: Backend | None, env_config: SimEnvConfig,
                without_critics: tuple[str, ...] = (), ego: tuple[ModelCard, Backend] | None = None,
                fallback: bool = True, planner: Mapping[str, Any] = MappingProxyType({})) -> Policy:
    if name == 'straight':
        return StraightPolicy()
    if name.startswith('mpc_') and name in POLICIES:
        return MpcPolicy(name[4:], card, backend, env_config, without_critics, ego, fallback, planner)
    raise ConfigError(f"unknown policy '{name}': choose from {', '.join(POLICIES)}")
