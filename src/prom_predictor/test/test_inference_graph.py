"""The graph `export` writes is PromNet's function with fewer FLOPs, for any weights and batch size."""
from __future__ import annotations

import pytest
import torch
from prom_predictor.inference_graph import PromNetInference, inference_graph
from prom_predictor.model import PromNetConfig, build_model, count_flops


@pytest.mark.parametrize('cfg', [PromNetConfig(), PromNetConfig(n_in=3, n_out=4, width_mult=0.5, channels=3,
                                                                  height=32, width=48),
                                 PromNetConfig(flow_base=True), PromNetConfig(motion=True, ego_warp=True),
                                 PromNetConfig(n_in=3, n_out=4, motion=True, height=32, width=32),
                                 PromNetConfig(flow_base=True, mask_calibration=True)],
                         ids=['shipped', 'small_rgb', 'flow_base', 'ego_warp', 'motion', 'calibrated_mask'])
def test_the_rearranged_graph_computes_what_promnet_computes(cfg):
    torch.manual_seed(0)
    model = build_model(cfg).eval()
    for bn in (model.bn1, model.bn2, model.bn3):  # trained-looking statistics, so that the batch norms matter
        bn.running_mean.uniform_(-0.5, 0.5)
        bn.running_var.uniform_(0.5, 2.0)
    if cfg.mask_calibration:  # fitted-looking, not the identity it starts as
        with torch.no_grad():
            model.mask_gain.uniform_(0.5, 2.0)
            model.mask_shift.uniform_(-2.0, 2.0)
    graph = inference_graph(model)
    assert isinstance(graph, PromNetInference)
    frames = torch.rand(2, cfg.n_in, cfg.channels, cfg.height, cfg.width)
    conditions = {}
    if cfg.motion:
        conditions['motion'] = torch.rand(2, cfg.n_in + cfg.n_out, 2) - 0.5
    if cfg.uses_base:
        conditions['base'] = torch.rand(2, cfg.n_out, cfg.channels, cfg.height, cfg.width)
    with torch.no_grad():
        for want, got in zip(model(frames, **conditions), graph(frames, **conditions), strict=True):
            assert want.shape == got.shape
            assert (want - got).abs().max() < 1e-5
    flops = count_flops(graph, cfg.n_in, cfg.channels, cfg.height, cfg.width)
    assert flops < 0.85 * count_flops(model, cfg.n_in, cfg.channels, cfg.height, cfg.width)
    # cut after the encoder's first n_in - 1 steps, it is still the same function
    motion = conditions.get('motion')
    with torch.no_grad():
        state = graph.encode_ahead(frames[:, :-1], None if motion is None else motion[:, :cfg.n_in - 1])
        finished = graph.finish(*state, frames[:, -1:], None if motion is None else motion[:, cfg.n_in - 1:],
                                conditions.get('base'))
        for want, got in zip(model(frames, **conditions), finished, strict=True):
            assert want.shape == got.shape
            assert (want - got).abs().max() < 1e-5


def test_the_paper_variant_is_exported_as_it_is():
    model = build_model(PromNetConfig(skip64=False, output='frame'))
    assert inference_graph(model) is model


def test_exporting_leaves_the_model_in_eval_mode(tmp_path):
    """torch.onnx.export puts back the mode it found on the module it exports: the wrapper's, not the model's. A
    model left in training mode moves its batch norms' statistics on every later forward (export's latent shape and
    FLOP count run one), and the graphs exported after that predicted other frames."""
    from prom_predictor.export import export_ahead, export_onnx

    cfg = PromNetConfig(n_in=3, n_out=2, width_mult=0.25, height=32, width=32)
    model = build_model(cfg).eval()
    model.bn1.running_mean.fill_(0.3)
    export_onnx(model, tmp_path / 'model.onnx', cfg.n_in, cfg.channels, cfg.height, cfg.width)
    assert export_ahead(model, tmp_path, cfg)
    assert not model.training
    with torch.no_grad():
        model(torch.zeros(1, cfg.n_in, 1, 32, 32))
    assert torch.all(model.bn1.running_mean == 0.3)
