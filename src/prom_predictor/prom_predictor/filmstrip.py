"""The filmstrip a person watches in rqt_image_view / rviz: the input frames on the top row, the predicted frames
below, oldest left, as one mono8 image (`predict` adds rows: the truth, a baseline). Plain numpy."""
from __future__ import annotations

import numpy as np

GAP = 2  # pixels between tiles
GAP_VALUE = 128


def to_mono8(frames: np.ndarray) -> np.ndarray:
    """float (T, C, H, W) in [0, 1] → uint8 (T, H, W) (colour frames are averaged to grey)."""
    grey = frames.mean(axis=1) if frames.shape[1] > 1 else frames[:, 0]
    return (np.clip(grey, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def filmstrip(*rows: np.ndarray) -> np.ndarray:
    """Rows of frames (T, C, H, W) in [0, 1], one strip row each, oldest left — the node's (inputs, predicted) —
    → uint8 (rows·(H + GAP) − GAP, cols·(W + GAP) − GAP), cols the longest row."""
    tiles = [to_mono8(r) for r in rows]
    _, h, w = tiles[0].shape
    cols = max(len(r) for r in tiles)
    strip = np.full((len(tiles) * (h + GAP) - GAP, cols * (w + GAP) - GAP), GAP_VALUE, np.uint8)
    for r, row in enumerate(tiles):
        for c, tile in enumerate(row):
            strip[r * (h + GAP):r * (h + GAP) + h, c * (w + GAP):c * (w + GAP) + w] = tile
    return strip
