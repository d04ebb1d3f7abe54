"""The metrics evaluation and the node's online self-evaluation report agree with the reference implementation."""
from __future__ import annotations

import numpy as np
import pytest
from prom_predictor.metrics import blurred, mse, psnr, ssim, ssim_of
from skimage.metrics import peak_signal_noise_ratio, structural_similarity


def _pairs(seed=0):
    rng = np.random.default_rng(seed)
    target = rng.random((3, 4, 64, 64))
    smooth = np.cumsum(np.cumsum(rng.random((3, 4, 64, 64)), axis=-1), axis=-2)
    smooth /= smooth.max()
    noisy = np.clip(target + rng.normal(0, 0.1, target.shape), 0, 1)
    return target, [noisy, smooth, target * 0.5, np.roll(target, 3, axis=-1)]


def test_ssim_matches_scikit_image_within_1e_6():
    target, preds = _pairs()
    for pred in preds:
        ours = ssim(pred, target)
        assert ours.shape == (3, 4)
        for i in range(3):
            for k in range(4):
                ref = structural_similarity(pred[i, k], target[i, k], data_range=1.0, gaussian_weights=True,
                                            sigma=1.5, use_sample_covariance=False)
                assert abs(ours[i, k] - ref) < 1e-6   # float32 SSIM against float64


def test_psnr_and_mse_match_scikit_image():
    target, preds = _pairs(1)
    for pred in preds:
        ours = psnr(pred, target)
        ref = peak_signal_noise_ratio(target[1, 2], pred[1, 2], data_range=1.0)
        assert abs(ours[1, 2] - ref) < 1e-9
        assert np.allclose(mse(pred, target), ((pred - target) ** 2).mean(axis=(-2, -1)))


def test_ssim_of_flat_bright_images_stays_within_1e_5_of_float64():
    """The worst case of SSIM in float32: variances as E[x²] − E[x]² of nearly constant bright images."""
    rng = np.random.default_rng(4)
    for level, other in ((0.9, 0.3), (0.95, 0.94), (1.0, 0.0)):
        pred = np.clip(level + rng.normal(0, 0.002, (64, 64)), 0, 1)
        target = np.clip(other + rng.normal(0, 0.002, (64, 64)), 0, 1)
        ref = structural_similarity(pred, target, data_range=1.0, gaussian_weights=True, sigma=1.5,
                                    use_sample_covariance=False)
        assert abs(ssim(pred, target) - ref) < 1e-5


def test_identical_images_score_perfectly():
    img = np.random.default_rng(2).random((64, 64))
    assert ssim(img, img) == pytest.approx(1.0)
    assert psnr(img, img) == np.inf and mse(img, img) == 0.0


def test_mismatched_shapes_are_a_clear_error():
    with pytest.raises(ValueError, match='same shape'):
        ssim(np.zeros((64, 64)), np.zeros((32, 32)))


def test_ssim_of_images_filtered_once_is_ssim_of_each_pair():
    """The self-evaluation filters a frame once for all its predictions: the same numbers as pair by pair."""
    target, preds = _pairs(3)
    frame = target[0]                                                   # (4, 64, 64), against 5 predictions of it
    many = np.stack([p[0] for p in preds] + [frame])                    # (5, 4, 64, 64)
    np.testing.assert_allclose(ssim_of(blurred(many), blurred(frame)), ssim(many, np.broadcast_to(frame, many.shape)),
                               rtol=0, atol=1e-12)
