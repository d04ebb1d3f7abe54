"""Messages → the core's plain data, with the checks that decide whether a prediction can be used.

Duck-typed on the message fields (prom_msgs/Prediction, sensor_msgs/Image), so it imports no ROS and is tested
with plain objects.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from prom_common.floor_warp import MAX_SIDE
from prom_common.image_encoding import grey_image
from prom_common.stamps import seconds

from mpc_planner.config import PlannerConfig
from mpc_planner.data import PredictedFrames
from mpc_planner.errors import PredictionRejected


def decode_prediction(msg: Any, config: PlannerConfig) -> PredictedFrames:
    """prom_msgs/Prediction → PredictedFrames; PredictionRejected (with the reason and the fix) when it does not
    match the configured horizon, latent shape or encoding."""
    if len(msg.frames) != config.horizon:
        raise PredictionRejected(f'{len(msg.frames)} frames, expected {config.horizon}: set the `horizon` '
                                 "parameter to the predictor's horizon", 'frames')
    # An empty latent_shape is a prediction without a latent (a model-free predictor such as the predictor's
    # backend:=optical_flow): no critic reads the latent, so it is taken whatever `latent_shape` is set to.
    shape = tuple(int(d) for d in msg.latent_shape)
    if config.latent_shape and shape and shape != tuple(config.latent_shape):
        raise PredictionRejected(f'latent shape {list(shape)}, expected {config.latent_shape}: set `latent_shape` '
                                 'to the model\'s (or [] to accept any)', 'latent')
    if len(msg.latent) != (int(np.prod(shape)) if shape else 0):
        raise PredictionRejected(f'{len(msg.latent)} latent values do not fill latent_shape {list(shape)}', 'latent')
    period = seconds(msg.frame_period)
    if not period > 0:
        raise PredictionRejected(f'frame_period {period} s is not positive', 'period')
    frames = []
    for k, image in enumerate(msg.frames):
        if image.encoding != config.frame_encoding:
            raise PredictionRejected(f"frame {k} has encoding '{image.encoding}', expected "
                                     f"'{config.frame_encoding}': set `frame_encoding` to the model's", 'encoding')
        try:
            frames.append(grey_image(image))
        except ValueError as e:
            raise PredictionRejected(f'frame {k}: {e}', 'image') from None
        if max(frames[-1].shape) >= MAX_SIDE:
            raise PredictionRejected(f'frame {k} is {frames[-1].shape[1]}×{frames[-1].shape[0]}: a predicted frame '
                                     f'must be under {MAX_SIDE} pixels a side', 'image')
        if frames[-1].shape != frames[0].shape:
            raise PredictionRejected(f'frame {k} is {frames[-1].shape[1]}×{frames[-1].shape[0]}, frame 0 '
                                     f'{frames[0].shape[1]}×{frames[0].shape[0]}: all frames must have one size',
                                     'image')
    latent = np.asarray(msg.latent, dtype=np.float32).reshape(shape or (0,))
    return PredictedFrames(seconds(msg.header.stamp), period, np.stack(frames), latent, str(msg.model_id),
                           planned_motion(msg, len(frames)), held_frames(msg, len(frames)))


def planned_motion(msg: Any, horizon: int) -> np.ndarray | None:
    """(K, 2) the planned rows of a Prediction's `motion` ((n_in + K) rows of v, w); None when it is empty (a
    prediction not conditioned on motion)."""
    motion = np.asarray(getattr(msg, 'motion', ()), dtype=np.float64)
    if not motion.size:
        return None
    if motion.size % 2 or motion.size // 2 <= horizon or not np.isfinite(motion).all():
        raise PredictionRejected(f'motion of {motion.size} values is not (input frames + {horizon}) finite rows of '
                                 '(v, w): see prom_msgs/Prediction.msg', 'motion')
    return motion.reshape(-1, 2)[-horizon:]


def held_frames(msg: Any, horizon: int) -> np.ndarray | None:
    """(K,) bool from a Prediction's `held_last`; None when no frame is held (or the field is empty: a predictor
    from before the field)."""
    held = np.asarray(getattr(msg, 'held_last', ()), dtype=bool)
    if held.size and held.size != horizon:
        raise PredictionRejected(f'held_last has {held.size} values for {horizon} frames: see '
                                 'prom_msgs/Prediction.msg', 'held')
    return held if held.any() else None
