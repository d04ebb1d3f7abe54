"""Image-quality metrics of predicted frames, in numpy: MSE, PSNR, SSIM.

All take `pred` and `target` of the same shape (..., H, W) with values in [0, data_range] and reduce over the last
two axes, returning an array of the leading shape (a float for a single image) — so (B, T, H, W) gives per-sample,
per-horizon scores. For colour, pass (..., C, H, W) and average over C yourself.

SSIM is Wang et al. (2004) as scikit-image computes it with `gaussian_weights=True, sigma=1.5,
use_sample_covariance=False`: an 11×11 Gaussian window (σ 1.5, truncated at 3.5σ), K1 = 0.01, K2 = 0.03, statistics
filtered with reflected borders and the map averaged after cropping the 5-pixel border the window cannot fill.
SSIM is computed in float32 with OpenCV's separable filter (2.7 times faster than float64 scipy.ndimage, which
matters to the node: it scores twenty SSIMs a tick): within 1e-8 of float64 on textured images, 5e-6 on flat bright
ones (the worst case: E[x²] − E[x]² in float32); MSE and PSNR in float64.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

SIGMA = 1.5
TRUNCATE = 3.5  # radius int(3.5 * 1.5 + 0.5) = 5 → an 11×11 window
K1, K2 = 0.01, 0.03
_CROP = 5
_RADIUS = int(TRUNCATE * SIGMA + 0.5)
_KERNEL = np.exp(-0.5 * (np.arange(-_RADIUS, _RADIUS + 1) / SIGMA) ** 2)
_KERNEL = (_KERNEL / _KERNEL.sum()).astype(np.float32)


def _pair(pred: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    p, t = np.asarray(pred, np.float64), np.asarray(target, np.float64)
    if p.shape != t.shape or p.ndim < 2:
        raise ValueError(f'pred and target must have the same shape (..., H, W); got {p.shape} and {t.shape}')
    return p, t


def mse(pred: np.ndarray, target: np.ndarray) -> np.ndarray:
    p, t = _pair(pred, target)
    return np.mean((p - t) ** 2, axis=(-2, -1))


def psnr(pred: np.ndarray, target: np.ndarray, data_range: float = 1.0) -> np.ndarray:
    """Peak signal-to-noise ratio in dB; +inf where the images are identical (as scikit-image)."""
    err = mse(pred, target)
    with np.errstate(divide='ignore'):
        return 10.0 * np.log10(data_range**2 / err)


def ssim(pred: np.ndarray, target: np.ndarray, data_range: float = 1.0) -> np.ndarray:
    """Mean structural similarity per image (see the module docstring for the exact definition)."""
    p, t = _pair(pred, target)
    return ssim_of(blurred(p), blurred(t), data_range)


@dataclass(frozen=True)
class Blurred:
    """An image with the Gaussian-filtered statistics SSIM takes of it alone, so that an image compared many times
    (a frame against every prediction of it) is filtered once."""
    pixels: np.ndarray   # float32 (..., H, W)
    mean: np.ndarray     # the pixels filtered
    mean_sq: np.ndarray  # their squares filtered


def blurred(images: np.ndarray) -> Blurred:
    x = np.ascontiguousarray(images, np.float32)
    if min(x.shape[-2:]) < 2 * _CROP + 1:
        raise ValueError(f'SSIM needs images of at least 11×11 pixels, got {x.shape[-2:]}')
    return Blurred(x, _blur(x), _blur(x * x))


def ssim_of(pred: Blurred, target: Blurred, data_range: float = 1.0) -> np.ndarray:
    """`ssim` of images already `blurred`, whose shapes broadcast (e.g. (M, C, H, W) predictions of one (C, H, W)
    frame); one more filtering per pair, of the product."""
    inner = (..., slice(_CROP, -_CROP), slice(_CROP, -_CROP))   # the map is averaged without its border
    mu_p, mu_t = pred.mean[inner], target.mean[inner]
    var_p = pred.mean_sq[inner] - mu_p**2
    var_t = target.mean_sq[inner] - mu_t**2
    cov = _blur(pred.pixels * target.pixels)[inner] - mu_p * mu_t
    c1, c2 = (K1 * data_range) ** 2, (K2 * data_range) ** 2
    s = ((2 * mu_p * mu_t + c1) * (2 * cov + c2)) / ((mu_p**2 + mu_t**2 + c1) * (var_p + var_t + c2))
    return s.mean(axis=(-2, -1), dtype=np.float64)


def _blur(x: np.ndarray) -> np.ndarray:
    """The Gaussian window over the last two axes of `x` (in float32), image by image; OpenCV's BORDER_REFLECT is
    scipy.ndimage's (and scikit-image's) 'reflect'."""
    images = np.ascontiguousarray(x, np.float32).reshape(-1, *x.shape[-2:])
    out = np.empty_like(images)
    for image, filtered in zip(images, out, strict=True):
        cv2.sepFilter2D(image, cv2.CV_32F, _KERNEL, _KERNEL, dst=filtered, borderType=cv2.BORDER_REFLECT)
    return out.reshape(x.shape)
