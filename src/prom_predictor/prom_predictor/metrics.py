"""Image-quality metrics of predicted frames, in numpy: MSE, PSNR, SSIM.

All take `pred` and `target` of the same shape (..., H, W) with values in [0, data_range] and reduce over the last
two axes, returning an array of the leading shape (a float for a single image) — so (B, T, H, W) gives per-sample,
per-horizon scores. For colour, pass (..., C, H, W) and average over C yourself.

SSIM is Wang et al. (2004) as scikit-image computes it with `gaussian_weights=True, sigma=1.5,
use_sample_covariance=False`: an 11×11 Gaussian window (σ 1.5, truncated at 3.5σ), K1 = 0.01, K2 = 0.03, statistics
filtered with reflected borders and the map averaged after cropping the 5-pixel border the window cannot fill.
"""
from __future__ import annotations

import numpy as np
from scipy.ndimage import gaussian_filter

SIGMA = 1.5
TRUNCATE = 3.5  # radius int(3.5 * 1.5 + 0.5) = 5 → an 11×11 window
K1, K2 = 0.01, 0.03
_CROP = 5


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
    if min(p.shape[-2:]) < 2 * _CROP + 1:
        raise ValueError(f'SSIM needs images of at least 11×11 pixels, got {p.shape[-2:]}')
    sigma = (0.0,) * (p.ndim - 2) + (SIGMA, SIGMA)

    def blur(x: np.ndarray) -> np.ndarray:
        return gaussian_filter(x, sigma=sigma, truncate=TRUNCATE, mode='reflect')

    mu_p, mu_t = blur(p), blur(t)
    var_p = blur(p * p) - mu_p**2
    var_t = blur(t * t) - mu_t**2
    cov = blur(p * t) - mu_p * mu_t
    c1, c2 = (K1 * data_range) ** 2, (K2 * data_range) ** 2
    s = ((2 * mu_p * mu_t + c1) * (2 * cov + c2)) / ((mu_p**2 + mu_t**2 + c1) * (var_p + var_t + c2))
    return s[..., _CROP:-_CROP, _CROP:-_CROP].mean(axis=(-2, -1))
