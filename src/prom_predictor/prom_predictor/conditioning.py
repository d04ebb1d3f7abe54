"""What a conditioned model takes besides the frames, from what the node hears, in plain Python.

A model card's `conditioning` names the inputs: `motion`, the robot's (v, w) by odometry at each input frame's stamp,
then the planner's newest velocity plan resampled to the predicted frames; `base`, the last frame warped along that
plan through the camera model (camera_info and the mounting parameters). Motion it has nothing for is taken as
standing still (zeros), so predictions go on without odometry or plan, and each says which it had; an ego-warp model
waits for camera_info, as the planner does, since no frame can be warped without it.
"""
from __future__ import annotations

import threading
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from prom_common.camera import CameraModel
from prom_common.floor_warp import plan_velocities

from prom_predictor.ego_warp import EgoWarp
from prom_predictor.errors import ConditioningError, PromError
from prom_predictor.model_card import ModelCard

KEEP_EXTRA_S = 1.0   # odometry kept beyond the input window and the timeout, for late frames


@dataclass(frozen=True)
class Conditions:
    """The extra inputs of one window, and where they came from."""
    motion: np.ndarray | None = None    # (1, n_in + n_out, 2) float32 (v m/s, w rad/s); None: not conditioned
    base: np.ndarray | None = None      # (1, n_out, C, H, W) float32: the last frame warped along the plan
    plan_stamp_ns: int = 0              # the VelocityPlan the planned rows came from; 0: none (zeros)
    missing: tuple[str, ...] = ()       # 'odometry' (some input frames), 'plan': zeros stood in for them


@dataclass(frozen=True)
class Plan:
    stamp_ns: int
    step: float                         # s per control
    controls: np.ndarray                # (K, 2) v, w


class EgoConditioning:
    """Odometry history, newest plan and camera of one node; `conditions(window)` assembles a window's inputs.
    Thread-safe: the subscriptions feed it while the inference thread reads it."""

    def __init__(self, card: ModelCard, motion_timeout: float, mounting: tuple[float, float, float]) -> None:
        self.card = card
        self.needs_motion = 'motion' in card.conditioning
        self.needs_camera = card.ego_warped
        self.motion_timeout = motion_timeout
        self.mounting = mounting                              # camera_height, camera_pitch, camera_x_offset
        self._lock = threading.Lock()
        self._odometry: deque[tuple[int, float, float]] = deque()   # (stamp ns, v, w), in stamp order
        self._plan: Plan | None = None
        self._intrinsics: tuple[tuple[float, ...], int, int] | None = None
        self._warp: EgoWarp | None = None
        self.received = {'odometry': 0, 'plan': 0, 'camera_info': 0}
        self.rejected = {'odometry': 0, 'plan': 0, 'camera_info': 0}
        self.without = {'odometry': 0, 'plan': 0}            # predictions with zeros standing in for them
        self.waiting = 0                                     # windows held back for camera_info
        self.last_missing: tuple[str, ...] | None = None     # of the last prediction; None before the first

    # --- inputs (the subscriptions' thread) ------------------------------------------------------------------------
    def on_odometry(self, stamp_ns: int, v: float, w: float) -> str:
        """An odometry twist; '' when taken, else why not. Stamps that go back start the history afresh."""
        if not (np.isfinite(v) and np.isfinite(w)):
            return self._reject('odometry', f'odometry with a non-finite twist (v {v}, w {w}) dropped')
        keep_ns = int((self.card.n_in * self.card.frame_period + self.motion_timeout + KEEP_EXTRA_S) * 1e9)
        with self._lock:
            self.received['odometry'] += 1
            if self._odometry and stamp_ns < self._odometry[-1][0]:
                self._odometry.clear()   # a new stream (a bag or simulator restarted)
            self._odometry.append((stamp_ns, float(v), float(w)))
            while self._odometry[0][0] < stamp_ns - keep_ns:
                self._odometry.popleft()
        return ''

    def on_plan(self, stamp_ns: int, step: float, linear_x: Sequence[float], angular_z: Sequence[float]) -> str:
        """A prom_msgs/VelocityPlan's contents; '' when taken (the newest to arrive is used), else why not."""
        controls = np.column_stack([np.asarray(linear_x, np.float32), np.asarray(angular_z, np.float32)]) \
            if len(linear_x) == len(angular_z) else None
        if controls is None or not len(controls):
            return self._reject('plan', f'velocity plan with {len(linear_x)} linear_x and {len(angular_z)} '
                                'angular_z values dropped: it needs one of each per step, at least one step')
        if not (np.isfinite(step) and step > 0) or not np.isfinite(controls).all():
            return self._reject('plan', f'velocity plan with step {step} s or non-finite velocities dropped')
        with self._lock:
            self.received['plan'] += 1
            self._plan = Plan(stamp_ns, float(step), controls)
        return ''

    def on_camera_info(self, k: Sequence[float], width: int, height: int) -> str:
        """A camera_info's intrinsics (the first, and any change); '' when taken, else why not."""
        intrinsics = (tuple(float(v) for v in k), int(width), int(height))
        if intrinsics == self._intrinsics:
            return ''
        try:
            warp = self._make_warp(intrinsics, self.mounting)
        except PromError as e:   # CameraModelError: uncalibrated, or no usable size
            return self._reject('camera_info', f'camera_info dropped: {e}')
        with self._lock:
            self.received['camera_info'] += 1
            self._intrinsics, self._warp = intrinsics, warp
        return ''

    def set_mounting(self, mounting: tuple[float, float, float]) -> None:
        """New camera_height, camera_pitch, camera_x_offset (parameters): the warp follows."""
        with self._lock:
            self.mounting = mounting
            if self._intrinsics is not None:
                self._warp = self._make_warp(self._intrinsics, mounting)

    def _make_warp(self, intrinsics: tuple[tuple[float, ...], int, int], mounting: tuple[float, float, float]
                   ) -> EgoWarp:
        height, pitch, x_offset = mounting
        k, width, image_height = intrinsics
        camera = CameraModel.from_camera_info(k, width, image_height, position=(x_offset, 0.0, height), pitch=pitch)
        card = self.card
        return EgoWarp(camera.scaled_to(card.width, card.height), card.frame_period, card.n_out)

    def _reject(self, kind: str, why: str) -> str:
        with self._lock:
            self.rejected[kind] += 1
        return why

    # --- a window's inputs (the inference thread) ------------------------------------------------------------------
    def conditions(self, frames: np.ndarray, stamps_ns: Sequence[int]) -> Conditions:
        """The extra inputs for frames (1, n_in, C, H, W) stamped `stamps_ns` (oldest first); ConditioningError
        while an ego-warp model has no camera_info."""
        if not self.needs_motion:
            return Conditions()
        with self._lock:
            times = np.array([t for t, _, _ in self._odometry], np.int64)
            twists = np.array([(v, w) for _, v, w in self._odometry], np.float64).reshape(-1, 2)
            plan, warp = self._plan, self._warp
        if self.needs_camera and warp is None:
            with self._lock:
                self.waiting += 1
            raise ConditioningError('waiting for camera_info (beside the image topic): an ego-warp model warps the '
                                    'last frame through the camera model, so it predicts only once that has come')
        card, timeout = self.card, self.motion_timeout
        past = past_motion(times, twists, np.asarray(stamps_ns, np.int64), timeout)      # (n_in, 2), NaN: none
        missing: tuple[str, ...] = ('odometry',) if np.isnan(past).any() else ()
        future = np.zeros((card.n_out, 2), np.float32)
        elapsed = (stamps_ns[-1] - plan.stamp_ns) / 1e9 if plan is not None else np.inf
        if plan is not None and abs(elapsed) <= timeout:
            future = plan_velocities(plan.controls, plan.step, elapsed, card.frame_period, card.n_out)
        else:
            missing += ('plan',)
        motion = np.concatenate([np.nan_to_num(past, nan=0.0), future]).astype(np.float32)[None]
        base = warp.predict(frames, motion).astype(np.float32) if self.needs_camera and warp is not None else None
        with self._lock:
            for kind in missing:
                self.without[kind] += 1
            self.last_missing = missing
        return Conditions(motion, base, plan.stamp_ns if 'plan' not in missing and plan is not None else 0, missing)

    # --- diagnostics -----------------------------------------------------------------------------------------------
    def health(self) -> tuple[str, list[tuple[str, str]]]:
        """(a warning, '' when none; key/values) for the node's diagnostic status."""
        if not self.needs_motion:
            return '', [('conditioning', 'base: the frames extrapolated by optical flow' if self.card.base_from_frames
                         else 'none')]
        with self._lock:
            received, rejected, without = dict(self.received), dict(self.rejected), dict(self.without)
            missing, waiting, intrinsics = self.last_missing, self.waiting, self._intrinsics
        values = [('conditioning', ', '.join(self.card.input_names[1:])),
                  *[(f'{kind}_received', str(n)) for kind, n in received.items()],
                  *[(f'{kind}_rejected', str(n)) for kind, n in rejected.items()],
                  *[(f'predictions_without_{kind}', str(n)) for kind, n in without.items()],
                  ('motion_source', 'none yet' if missing is None else
                   'odometry and plan' if not missing else f'standing in for {" and ".join(missing)}')]
        if self.needs_camera:
            values += [('camera_info', f'{intrinsics[1]}×{intrinsics[2]}' if intrinsics else 'none yet'),
                       ('windows_waiting_for_camera_info', str(waiting))]
        if self.needs_camera and intrinsics is None:
            return 'waiting for camera_info: the ego-warp model cannot predict without it', values
        if missing:
            return (f'no fresh {" and no ".join(missing)}: predicting as if the robot stood still there '
                    "(check the 'odom' and 'mpc/velocity_plan' topics)"), values
        return '', values


def past_motion(times_ns: np.ndarray, twists: np.ndarray, stamps_ns: np.ndarray, timeout: float) -> np.ndarray:
    """(n_in, 2) (v, w) of the odometry sample nearest each stamp (times_ns (M,) int64 in order, twists (M, 2));
    NaN where none lies within `timeout` s."""
    out = np.full((len(stamps_ns), 2), np.nan)
    if not len(times_ns):
        return out
    after = np.clip(np.searchsorted(times_ns, stamps_ns), 0, len(times_ns) - 1)
    before = np.maximum(after - 1, 0)
    nearest = np.where(np.abs(times_ns[after] - stamps_ns) < np.abs(times_ns[before] - stamps_ns), after, before)
    close = np.abs(times_ns[nearest] - stamps_ns) <= round(timeout * 1e9)
    out[close] = twists[nearest[close]]
    return out
