"""Messages → the core's plain data, with the checks that decide whether a prediction can be used.

Duck-typed on the message fields (prom_msgs/Prediction, sensor_msgs/Image), so it imports no ROS and is tested
with plain objects.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from mpc_planner.config import PlannerConfig
from mpc_planner.data import PredictedFrames
from mpc_planner.errors import PredictionRejected

CHANNELS = {'mono8': 1, '8UC1': 1, 'rgb8': 3, 'bgr8': 3, 'rgba8': 4, 'bgra8': 4}
GREY_WEIGHTS = {'rgb8': (0.299, 0.587, 0.114), 'bgr8': (0.114, 0.587, 0.299),
                'rgba8': (0.299, 0.587, 0.114, 0.0), 'bgra8': (0.114, 0.587, 0.299, 0.0)}


def seconds(stamp: Any) -> float:
    """builtin_interfaces Time or Duration → seconds."""
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)


def grey_image(image: Any) -> np.ndarray:
    """sensor_msgs/Image (8-bit encodings) → (H, W) uint8 grey. ValueError saying what is wrong."""
    encoding = image.encoding
    if encoding not in CHANNELS:
        raise ValueError(f"encoding '{encoding}' is not supported (use one of {', '.join(CHANNELS)})")
    channels, height, width, step = CHANNELS[encoding], int(image.height), int(image.width), int(image.step)
    data = np.frombuffer(image.data, dtype=np.uint8)
    if height <= 0 or width <= 0 or step < width * channels or data.size < step * height:
        raise ValueError(f'{width}×{height} {encoding} image with step {step} carries {data.size} bytes: '
                         'the size fields do not match the data')
    pixels = data[:step * height].reshape(height, step)[:, :width * channels].reshape(height, width, channels)
    if channels == 1:
        return pixels[..., 0]
    grey = pixels.astype(np.float32) @ np.asarray(GREY_WEIGHTS[encoding], dtype=np.float32)
    return np.clip(grey + 0.5, 0, 255).astype(np.uint8)


def decode_prediction(msg: Any, config: PlannerConfig) -> PredictedFrames:
    """prom_msgs/Prediction → PredictedFrames; PredictionRejected (with the reason and the fix) when it does not
    match the configured horizon, latent shape or encoding."""
    if len(msg.frames) != config.horizon:
        raise PredictionRejected(f'{len(msg.frames)} frames, expected {config.horizon}: set the `horizon` '
                                 "parameter to the predictor's horizon", 'frames')
    shape = tuple(int(d) for d in msg.latent_shape)
    if config.latent_shape and shape != tuple(config.latent_shape):
        raise PredictionRejected(f'latent shape {list(shape)}, expected {config.latent_shape}: set `latent_shape` '
                                 'to the model\'s (or [] to accept any)', 'latent')
    if len(msg.latent) != int(np.prod(shape)):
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
        if frames[-1].shape != frames[0].shape:
            raise PredictionRejected(f'frame {k} is {frames[-1].shape[1]}×{frames[-1].shape[0]}, frame 0 '
                                     f'{frames[0].shape[1]}×{frames[0].shape[0]}: all frames must have one size',
                                     'image')
    latent = np.asarray(msg.latent, dtype=np.float32).reshape(shape)
    return PredictedFrames(seconds(msg.header.stamp), period, np.stack(frames), latent, str(msg.model_id))
