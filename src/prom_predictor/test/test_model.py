"""PROM-Net keeps the contract the node relies on, has the size the paper's description implies, and rebuilds from
its config."""
from __future__ import annotations

import pytest
import torch
from prom_predictor.model import (
    FcLstmConfig,
    PromNetConfig,
    build_model,
    config_from_dict,
    config_to_dict,
    count_flops,
    count_params,
)


def _convlstm(cin: int, hidden: int, k: int = 5) -> int:
    return 4 * hidden * (cin + hidden) * k * k + 4 * hidden  # one convolution over [x, h] → four gates


def test_paper_config_parameter_count_is_the_described_architecture():
    # Written out layer by layer from the description (docs/prom_net.md), independently of the module code.
    expected = (
        (1 * 8 * 9 + 8) + (8 * 16 * 25 + 16)  # conv 8 3×3, conv 16 5×5 stride 2
        + _convlstm(16, 16) + _convlstm(16, 32)  # encoder E1 16×16, E2 8×8 (the latent)
        + _convlstm(0, 32) + 2 * 32 + (32 * 16 * 16 + 16)  # D1 (no input) + BN + deconv 32→16
        + _convlstm(32, 16) + 2 * 16 + (16 * 8 * 16 + 8)  # D2 [up, E1 skip] + BN + deconv 16→8
        + _convlstm(16, 8) + 2 * 8 + (8 * 8 * 16 + 8)  # D3 [up, conv1 skip] + BN + deconv 8→8
        + (16 * 1 * 9 + 1)  # output conv over [up, full-size conv1 skip]
    )
    model = build_model(PromNetConfig(output='frame'))
    assert count_params(model) == expected == 418_465
    # the composite output (the default) adds one output channel, the mask: 16 × 3×3 weights and a bias
    assert count_params(build_model(PromNetConfig())) == expected + 16 * 9 + 1
    # ~1.45 GFLOP per 10-in/10-out prediction: far below what a CPU does in the 100 ms frame period.
    assert 1.3e9 < count_flops(model, 10, 1, 64, 64) < 1.6e9


@pytest.mark.parametrize('output', ['frame', 'composite'])
@pytest.mark.parametrize('channels', [1, 3])
def test_forward_contract(channels, output):
    cfg = PromNetConfig(width_mult=0.25, channels=channels, n_in=4, n_out=3, output=output)
    model = build_model(cfg).eval()
    frames = torch.rand(2, 4, channels, 64, 64)
    with torch.no_grad():
        predicted, latent = model(frames)
    assert predicted.shape == (2, 3, channels, 64, 64)
    assert latent.shape == (2, *cfg.latent_shape) == (2, 8, 8, 8)
    assert predicted.min() >= 0 and predicted.max() <= 1


@pytest.mark.parametrize('skip64', [True, False])
def test_composite_output_is_the_last_frame_where_the_mask_is_open_and_drawn_where_shut(skip64):
    torch.manual_seed(0)
    model = build_model(PromNetConfig(n_in=3, n_out=2, skip64=skip64)).eval()
    last = model.head if skip64 else model.up3  # the layer whose last output channel is the mask's logit
    frames = torch.rand(1, 3, 1, 64, 64)
    with torch.no_grad():
        last.bias[-1] = 30.0  # mask = 1 everywhere
        opened, _ = model(frames)
        last.bias[-1] = -30.0  # mask = 0 everywhere
        shut, _ = model(frames)
    assert torch.allclose(opened, frames[:, -1:].expand_as(opened), atol=1e-6)
    assert not torch.allclose(shut, frames[:, -1:].expand_as(shut), atol=1e-2)


def test_paper_latent_is_32x8x8():
    assert PromNetConfig().latent_shape == [32, 8, 8]


def test_prediction_depends_on_the_input_history():
    torch.manual_seed(0)
    model = build_model(PromNetConfig(n_in=3, n_out=2)).eval()  # full width: a 2-channel ReLU can stay silent
    a = torch.rand(1, 3, 1, 64, 64)
    b = a.clone()
    b[:, 0] = torch.rand(1, 64, 64)  # only the oldest frame differs
    with torch.no_grad():
        (pa, la), (pb, lb) = model(a), model(b)
    assert not torch.equal(la, lb) and not torch.equal(pa, pb)  # at init the influence is small, but there


def test_fc_lstm_contract():
    cfg = FcLstmConfig(hidden=16, n_in=3, n_out=2, height=16, width=16)
    predicted, latent = build_model(cfg)(torch.rand(2, 3, 1, 16, 16))
    assert predicted.shape == (2, 2, 1, 16, 16) and latent.shape == (2, 16)


def test_config_round_trip_and_bad_configs():
    cfg = PromNetConfig(width_mult=0.5, channels=3)
    assert config_from_dict(config_to_dict(cfg)) == cfg
    with pytest.raises(ValueError, match='unknown fields'):
        config_from_dict({'arch': 'prom_net', 'filters': 3})
    with pytest.raises(ValueError, match='unknown architecture'):
        config_from_dict({'arch': 'transformer'})
    with pytest.raises(ValueError, match='multiple of 8'):
        build_model(PromNetConfig(height=60))
    with pytest.raises(ValueError, match='output must be one of'):
        build_model(PromNetConfig(output='residual'))


def test_a_motion_conditioned_model_depends_on_the_past_and_the_planned_motion():
    torch.manual_seed(0)
    model = build_model(PromNetConfig(n_in=3, n_out=2, motion=True)).eval()
    frames = torch.rand(1, 3, 1, 64, 64)
    still = torch.zeros(1, 5, 2)
    turning_before, turning_after = still.clone(), still.clone()
    turning_before[:, :3, 1] = 1.0                    # it turned while the inputs were taken
    turning_after[:, 3:, 1] = 1.0                     # it will turn on the way to the predicted frames
    with torch.no_grad():
        (p0, l0), (p1, l1), (p2, l2) = (model(frames, m) for m in (still, turning_before, turning_after))
    assert l0.shape == (1, 32, 8, 8)
    assert not torch.equal(l0, l1) and not torch.equal(p0, p1)        # the past motion reaches the latent
    assert torch.equal(l0, l2) and not torch.equal(p0, p2)            # the plan only the forecast
    with pytest.raises(ValueError, match='conditioned on motion'):
        model(frames)


def test_an_ego_warp_model_starts_from_the_warped_frame_and_needs_it():
    torch.manual_seed(0)
    model = build_model(PromNetConfig(n_in=3, n_out=2, ego_warp=True, motion=True)).eval()
    frames, motion = torch.rand(1, 3, 1, 64, 64), torch.zeros(1, 5, 2)
    base = torch.rand(1, 2, 1, 64, 64)   # stands in for the last frame warped along the plan
    with torch.no_grad():
        predicted, _ = model(frames, motion, base)
        other, _ = model(frames, motion, torch.rand(1, 2, 1, 64, 64))
    # untrained, it keeps the warped frame (mask ≈ 0.98): far nearer the base than the last input frame
    assert (predicted - base).abs().mean() < 0.1 * (predicted - frames[:, -1:]).abs().mean()
    assert not torch.equal(predicted, other)
    with pytest.raises(ValueError, match='ego-warped'):
        model(frames, motion)
    with pytest.raises(ValueError, match='needs motion'):
        PromNetConfig(ego_warp=True).validate()
