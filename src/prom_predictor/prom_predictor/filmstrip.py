"""The filmstrip a person watches in rqt_image_view / rviz: the input frames on the top row, the predicted frames
below, oldest left, as one mono8 image. Plain numpy."""
from __future__ import annotations

import numpy as np

GAP = 2  # pixels between tiles
GAP_VALUE = 128


def to_mono8(frames: np.ndarray) -> np.ndarray:
    """float (T, C, H, W) in [0, 1] → uint8 (T, H, W) (colour frames are averaged to grey)."""
    grey = frames.mean(axis=1) if frames.shape[1] > 1 else frames[:, 0]
    return (np.clip(grey, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def filmstrip(inputs: np.ndarray, predicted: np.ndarray) -> np.ndarray:
    """inputs (n_in, C, H, W) and predicted (n_out, C, H, W) in [0, 1] → uint8 (2H + GAP, cols·(W + GAP) − GAP)."""
    rows = [to_mono8(inputs), to_mono8(predicted)]
    _, h, w = rows[0].shape
    cols = max(len(r) for r in rows)
    strip = np.full((2 * h + GAP, cols * (w + GAP) - GAP), GAP_VALUE, np.uint8)
    for r, tiles in enumerate(rows):
        for c, tile in enumerate(tiles):
            strip[r * (h + GAP):r * (h + GAP) + h, c * (w + GAP):c * (w + GAP) + w] = tile
    return strip
