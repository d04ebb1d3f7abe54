"""Foreground model: what in a frame differs from the static background, and where it touches the floor.

The background is a per-pixel median over the most recent frames: an obstacle that moves is in any one pixel for
less than half of them, so it drops out, while the static scene (floor, walls) stays. Its weakness: an obstacle that
stands still for more than half the window becomes background. On a moving camera, `MovingBackground` first warps
each remembered frame to the view it is wanted for (prom_common.floor_warp: exact for the floor).
"""
from __future__ import annotations

from collections import deque

import cv2
import numpy as np
from prom_common.camera import CameraModel
from prom_common.floor_warp import warp

from mpc_planner.optimizer import relative_pose


class BackgroundModel:
    """Per-pixel median of the last `capacity` frames. The frames are kept sorted pixel by pixel, each new one put
    in and the one it pushes out taken out, so the median is two rows of that stack: a few passes over it per frame
    instead of a median over the whole window (30 frames of 64 × 64: 0.3 against 2.3 ms)."""

    def __init__(self, capacity: int) -> None:
        self.frames: deque[np.ndarray] = deque(maxlen=capacity)   # each (H, W) uint8, oldest first
        self._sorted: np.ndarray | None = None                    # (len, H·W): each pixel's values, ascending
        self._estimate: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.frames)

    def update(self, frame: np.ndarray) -> None:
        if frame.dtype != np.uint8:
            raise ValueError(f'background frames are uint8 grey images, not {frame.dtype}')
        if self.frames and self.frames[0].shape != frame.shape:
            self.frames.clear()   # a new frame size: the old background says nothing about it
            self._sorted = None
        stack = np.zeros((0, frame.size), frame.dtype) if self._sorted is None else self._sorted
        if len(self.frames) == self.frames.maxlen:
            stack = _take_out(stack, self.frames[0].reshape(-1))
        stack = _put_in(stack, np.ascontiguousarray(frame).reshape(-1))
        self.frames.append(frame)
        self._sorted, self._estimate = stack, None

    def estimate(self) -> np.ndarray | None:
        """(H, W) float32 background, or None before the first frame."""
        if not self.frames:
            return None
        if self._estimate is None:
            assert self._sorted is not None
            n = len(self._sorted)   # the mean of the two middle values (the same one for an odd count), as np.median
            median = (self._sorted[(n - 1) // 2].astype(np.float32) + self._sorted[n // 2]) * np.float32(0.5)
            self._estimate = median.reshape(self.frames[-1].shape)
        return self._estimate


def _take_out(stack: np.ndarray, values: np.ndarray) -> np.ndarray:
    """(n, P) uint8 sorted per column, (P,) one value of each column → (n − 1, P) sorted, that value taken out once:
    row r keeps stack[r] where that is below the value, else takes stack[r + 1] (uint8 arithmetic wraps, exactly)."""
    below = stack[:-1] < values
    return stack[1:] + (stack[:-1] - stack[1:]) * below


def _put_in(stack: np.ndarray, values: np.ndarray) -> np.ndarray:
    """(n, P) sorted per column, (P,) → (n + 1, P) sorted, each value put into its column: row r of the result is
    max(stack[r − 1], min(stack[r], value)), with stack[−1] below and stack[n] above everything."""
    out = np.empty((len(stack) + 1, stack.shape[1]), stack.dtype)
    np.minimum(stack, values, out=out[:-1])
    out[-1] = values
    np.maximum(out[1:], stack, out=out[1:])
    return out


class MovingBackground:
    """Per-pixel median of the last `capacity` frames, each warped from the pose it was seen from to the pose the
    background is wanted at (poses in one frame, e.g. odometry). A pixel that fewer than `MIN_VIEWS` of them saw
    (the robot turned, or drove towards what they show) is unknown: NaN, never foreground."""

    MIN_VIEWS = 3   # a median over fewer cannot outvote a mover that stood there in one of them

    def __init__(self, capacity: int) -> None:
        self.frames: deque[tuple[np.ndarray, np.ndarray]] = deque(maxlen=capacity)   # (H, W) uint8, (3,) pose

    def __len__(self) -> int:
        return len(self.frames)

    def update(self, frame: np.ndarray, pose: np.ndarray) -> None:
        if self.frames and self.frames[0][0].shape != frame.shape:
            self.frames.clear()
        self.frames.append((frame, np.asarray(pose, dtype=np.float64)))

    def estimate(self, pose: np.ndarray, camera: CameraModel) -> np.ndarray | None:
        """(H, W) float32 background as seen from `pose` (NaN where unknown), `camera` at the frames' size; None
        before a frame."""
        if not self.frames:
            return None
        views = np.stack([warp(frame.astype(np.float32), camera, tuple(relative_pose(pose, seen)), outside=np.nan)
                          for frame, seen in self.frames])
        seen_by = np.count_nonzero(~np.isnan(views), axis=0)
        # the median of each pixel's seen values (np.nanmedian's, at less than half its cost): sorted, NaN go last
        ordered = np.sort(views, axis=0)
        lower = np.take_along_axis(ordered, np.maximum(seen_by - 1, 0)[None] // 2, axis=0)[0]
        upper = np.take_along_axis(ordered, seen_by[None] // 2, axis=0)[0]   # = lower for an odd count
        median = (lower + upper) / np.float32(2.0)
        return np.where(seen_by >= min(self.MIN_VIEWS, len(self.frames)), median, np.nan).astype(np.float32)


def foreground_mask(frame: np.ndarray, background: np.ndarray, threshold: int, min_blob_pixels: int) -> np.ndarray:
    """(H, W) bool: pixels that differ from the background by at least `threshold`, in blobs of at least
    `min_blob_pixels` pixels (where the background is NaN, unknown, nothing is foreground)."""
    return foreground_masks(frame[None], background[None], threshold, min_blob_pixels)[0]


def foreground_masks(frames: np.ndarray, backgrounds: np.ndarray, threshold: int, min_blob_pixels: int
                     ) -> np.ndarray:
    """(K, H, W) bool: `foreground_mask` of each frame against its background ((K, H, W), or one (1, H, W) for
    all), the K frames labelled in one pass, stacked with an empty row between them so no blob joins two."""
    mask = np.abs(frames.astype(np.float32) - backgrounds) >= threshold
    if min_blob_pixels <= 1 or not mask.any():
        return mask
    K, H, W = mask.shape
    stacked = np.zeros((K, H + 1, W), np.uint8)
    stacked[:, :H] = mask
    n, labels, stats, _ = cv2.connectedComponentsWithStats(stacked.reshape(K * (H + 1), W), connectivity=8)
    keep = stats[:, cv2.CC_STAT_AREA] >= min_blob_pixels
    keep[0] = False   # label 0 is the background
    return keep[labels].reshape(K, H + 1, W)[:, :H]


def drop_low(mask: np.ndarray, camera: CameraModel, min_height: float) -> np.ndarray:
    """(H, W) bool `mask` without what is lower than `min_height` (m), blob by blob and column by column: a blob's
    pixels in one column, standing on the floor at their bottom edge, reach the height that their top edge sees over
    that distance (`CameraModel.height_above`). Flat things on the floor (debris, markings, a stripe across the view,
    shadows) stay below it; a robot or a person does not, gaps in its blob included. Columns whose bottom is at or
    above the horizon are kept (they give no floor points anyway)."""
    if min_height <= 0.0 or not mask.any():
        return mask
    H, W = mask.shape
    _, labels = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    rows, columns = np.nonzero(labels)
    # one key per (blob, column) pair, numbered densely: a noisy frame's many blobs times its width would not fit
    keys, pair = np.unique(labels[rows, columns].astype(np.int64) * W + columns, return_inverse=True)
    top = np.full(len(keys), H, np.intp)
    bottom = np.full(len(keys), -1, np.intp)
    np.minimum.at(top, pair, rows)
    np.maximum.at(bottom, pair, rows)
    u = (keys % W).astype(np.float64)
    contact = camera.pixel_to_floor(np.column_stack([u, bottom + 0.5]))
    height = camera.height_above(np.column_stack([u, top - 0.5]), contact)
    tall = ~np.isfinite(height) | (height >= min_height)
    out = np.zeros_like(mask, dtype=bool)
    out[rows, columns] = tall[pair]
    return out


def ground_contacts(mask: np.ndarray) -> np.ndarray:
    """(M, 2) pixels (u, v) where the foreground meets the floor: in each column, the bottom edge of its lowest
    foreground pixel (things stand on the floor, so their lowest visible point is where they touch it)."""
    H = mask.shape[0]
    columns = np.flatnonzero(mask.any(axis=0))
    lowest = H - 1 - np.argmax(mask[::-1, columns], axis=0)      # row of the lowest foreground pixel per column
    return np.column_stack([columns.astype(np.float64), lowest + 0.5])


def blob_bottom_centre(mask: np.ndarray) -> np.ndarray | None:
    """(2,) pixel (u, v) at the bottom centre of the largest foreground blob; None when there is none."""
    if not mask.any():
        return None
    n, labels, stats, centroids = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    largest = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    lowest_row = stats[largest, cv2.CC_STAT_TOP] + stats[largest, cv2.CC_STAT_HEIGHT] - 1
    return np.array([centroids[largest, 0], lowest_row + 0.5])          # bottom edge of its lowest row
