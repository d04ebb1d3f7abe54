"""Message conversion at the ROS edge: core results → prom_msgs/Prediction, sensor_msgs/Image.
Uses only the message classes (no rclpy node), so it is tested with plain pytest."""
from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Duration
from prom_common.diagnostics import diagnostic_status  # noqa: F401 - the node's import
from prom_common.stamps import to_time
from sensor_msgs.msg import Image
from std_msgs.msg import Header

from prom_msgs.msg import Prediction
from prom_predictor.conditioning import Conditions
from prom_predictor.filmstrip import to_mono8
from prom_predictor.stream import Window


def image_message(pixels: np.ndarray, stamp: int, frame_id: str) -> Image:
    """uint8 (H, W) → mono8, or uint8 (H, W, 3) → rgb8."""
    height, width = pixels.shape[:2]
    channels = 1 if pixels.ndim == 2 else pixels.shape[2]
    return Image(header=Header(stamp=to_time(stamp), frame_id=frame_id), height=height, width=width,
                 encoding='mono8' if channels == 1 else 'rgb8', is_bigendian=0, step=width * channels,
                 data=np.ascontiguousarray(pixels).tobytes())


def prediction_message(window: Window, predicted: np.ndarray, latent: np.ndarray, frame_period_ns: int,
                       model_id: str, frame_id: str, conditions: Conditions | None = None,
                       held_last: np.ndarray | None = None) -> Prediction:
    """predicted (1, n_out, C, H, W) in [0, 1], latent (1, *latent_shape) → Prediction; frames[k] is stamped
    window.stamp_ns + (k + 1)·frame_period (mono8 for a grey model, rgb8 for an RGB one). An empty latent (a
    model-free backend's, (1, 0)) goes out as latent [] with latent_shape []. The motion a conditioned model was
    given goes out row-major in `motion`, with its plan's stamp; none: motion [] and plan_stamp zero. `held_last`
    (n_out,) bool: the frames that are the last input held (the predictor's fallback); None: none."""
    conditions = conditions or Conditions()
    motion = conditions.motion
    frames = predicted[0]
    if frames.shape[1] == 1:
        pixels = to_mono8(frames)  # (n_out, H, W)
    else:
        pixels = (np.clip(frames, 0.0, 1.0).transpose(0, 2, 3, 1) * 255.0 + 0.5).astype(np.uint8)
    base = window.stamp_ns
    return Prediction(
        header=Header(stamp=to_time(base), frame_id=frame_id),
        frame_period=to_time(frame_period_ns, Duration),
        frames=[image_message(p, base + (k + 1) * frame_period_ns, frame_id) for k, p in enumerate(pixels)],
        latent=np.ascontiguousarray(latent[0], np.float32).ravel(),
        latent_shape=list(latent.shape[1:]) if latent.size else [],
        model_id=model_id,
        input_stamps=[to_time(s) for s in window.stamps_ns],
        motion=np.zeros(0, np.float32) if motion is None else np.ascontiguousarray(motion[0], np.float32).ravel(),
        plan_stamp=to_time(conditions.plan_stamp_ns),
        held_last=[False] * len(pixels) if held_last is None else [bool(h) for h in held_last])
