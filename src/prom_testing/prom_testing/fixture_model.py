"""A tiny stand-in model with the shipped model's I/O contract, for tests and benchmarks of the node side.

`write_fixture_model(folder)` exports a copy-last-frame predictor (every predicted frame is the newest input frame)
whose latent is a 3×3 convolution of the newest frame average-pooled to `latent_shape`, as ONNX and safetensors, and
writes a model card beside them, exactly as a trained model is shipped. The node, its tests and the latency benchmark
run against it while no trained model exists; the torch backend rebuilds it through the card's `arch['loader']`.
"""
from __future__ import annotations

import math
import os
import warnings
from pathlib import Path
from typing import Any

from prom_predictor.model_card import ModelCard, TensorSpec, load_card

LOADER = 'prom_testing.fixture_model:load_model'


def _module(arch: dict[str, Any]) -> Any:
    import torch
    from torch import nn

    class CopyLast(nn.Module):
        """frames (B, n_in, C, H, W) → (predicted (B, n_out, C, H, W), latent (B, *latent_shape))."""

        def __init__(self) -> None:
            super().__init__()
            self.n_out = int(arch['n_out'])
            self.latent_shape = [int(d) for d in arch['latent_shape']]
            self.conv = nn.Conv2d(int(arch['channels']), self.latent_shape[0], 3, padding=1)

        def forward(self, frames: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
            last = frames[:, -1]  # (B, C, H, W)
            predicted = last.unsqueeze(1).expand(-1, self.n_out, -1, -1, -1).contiguous()
            size = (self.latent_shape[1], self.latent_shape[2])
            latent = nn.functional.adaptive_avg_pool2d(torch.relu(self.conv(last)), size)
            return predicted, latent  # (B, n_out, C, H, W), (B, *latent_shape)

    torch.manual_seed(0)
    return CopyLast().eval()


def load_model(card: ModelCard) -> Any:
    """The card's fixture as an eval-mode torch module (the torch backend's loader for fixture cards)."""
    from safetensors.torch import load_file

    module = _module(card.arch)
    module.load_state_dict(load_file(str(card.weights_path)))
    return module.eval()


def write_fixture_model(folder: str | os.PathLike[str], *, n_in: int = 10, n_out: int = 10, height: int = 64,
                        width: int = 64, channels: int = 1, frame_period: float = 0.1,
                        latent_shape: tuple[int, ...] = (4, 8, 8), name: str = 'fixture_copy_last',
                        backends: bool = False) -> Path:
    """Export the fixture into `folder` (card.json, weights.safetensors, model.onnx; with `backends` also the
    OpenVINO IR and an int8 ONNX calibrated on random frames, as `export` writes them); the card's path."""
    import torch
    from safetensors.torch import save_file

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    arch = {'loader': LOADER, 'n_out': n_out, 'channels': channels, 'latent_shape': list(latent_shape)}
    module = _module(arch)
    save_file({k: v.contiguous() for k, v in module.state_dict().items()}, str(folder / 'weights.safetensors'))
    example = torch.zeros(1, n_in, channels, height, width)
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')  # the legacy exporter's deprecation notice
        torch.onnx.export(module, (example,), str(folder / 'model.onnx'), input_names=['frames'],
                          output_names=['predicted', 'latent'], dynamo=False, opset_version=17)
    conv_flops = 2 * 9 * channels * latent_shape[0] * height * width
    card = ModelCard(
        id='', name=name, arch=arch, n_in=n_in, n_out=n_out, height=height, width=width, channels=channels,
        frame_period=frame_period, latent_shape=list(latent_shape), weights='weights.safetensors', onnx='model.onnx',
        inputs=[TensorSpec('frames', [1, n_in, channels, height, width], 'float32', [0.0, 1.0])],
        outputs=[TensorSpec('predicted', [1, n_out, channels, height, width], 'float32', [0.0, 1.0]),
                 TensorSpec('latent', [1, *latent_shape], 'float32', [0.0, math.inf])],
        training={'note': 'untrained test fixture: predicts the newest input frame for every horizon'},
        params=sum(p.numel() for p in module.parameters()), flops=conv_flops, root=folder)
    if backends:
        import numpy as np
        from prom_predictor.export import INT8_ONNX, OPENVINO_IR, WEIGHTS, export_int8, export_openvino

        export_openvino(folder / 'model.onnx', folder / OPENVINO_IR[0])
        calibration = np.random.default_rng(0).random((4, n_in, channels, height, width), dtype=np.float32)
        export_int8(folder / 'model.onnx', folder / INT8_ONNX, {'frames': calibration})
        card.backends = {'openvino': {'files': list(OPENVINO_IR)}, 'onnxruntime_int8': {'files': [INT8_ONNX]},
                         'torch': {'files': [WEIGHTS]}}
    card.record_files()
    card.save(folder / 'card.json')
    return load_card(folder).root / 'card.json'


def write_ego_fixture_model(folder: str | os.PathLike[str], *, n_in: int = 10, n_out: int = 10, size: int = 64,
                            width_mult: float = 0.25, name: str = 'fixture_ego_warp', backends: bool = False,
                            flow_base: bool = False) -> Path:
    """An untrained ego-warp PROM-Net (conditioned on motion and the ego-warped frame) exported into `folder` as
    `export` writes a trained one (with `backends`, also the OpenVINO IR, the graph cut for onnxruntime_ahead and the
    torch weights as backends; never the int8 model, which needs data): its mask starts at ≈ 0.98 on the warped
    frame, so it predicts about what the ego warp does. With `flow_base`, a flow-base PROM-Net instead (no motion;
    its base is the frames extrapolated by optical flow), which predicts about what optical flow does. The card's
    path."""
    import json

    import torch
    from prom_predictor.export import ONNX, OPENVINO_IR, WEIGHTS, build_card, export_ahead, export_onnx, export_openvino
    from prom_predictor.inference import AHEAD_ONNX
    from prom_predictor.model import PromNetConfig, build_model, config_to_dict
    from safetensors.torch import save_file

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    cfg = PromNetConfig(n_in=n_in, n_out=n_out, height=size, width=size, width_mult=width_mult, motion=not flow_base,
                        ego_warp=not flow_base, flow_base=flow_base)
    torch.manual_seed(0)
    model = build_model(cfg).eval()
    arch = config_to_dict(cfg)
    save_file({k: v.contiguous() for k, v in model.state_dict().items()}, str(folder / WEIGHTS),
              metadata={'arch': json.dumps(arch)})
    export_onnx(model, folder / ONNX, n_in, cfg.channels, size, size)
    training = {'data': {'frame_period': 0.1}, 'note': 'untrained test fixture: about the '
                + ('optical-flow extrapolation' if flow_base else 'ego warp') + ' of the last frame'}
    card = build_card(name, arch, training, model, {})
    if backends:
        export_openvino(folder / ONNX, folder / OPENVINO_IR[0])
        card.backends = {'openvino': {'files': list(OPENVINO_IR)}, 'torch': {'files': [WEIGHTS]}}
        if export_ahead(model, folder, cfg):
            card.backends['onnxruntime_ahead'] = {'files': list(AHEAD_ONNX)}
    card.root = folder
    card.record_files()
    card.save(folder / 'card.json')
    return load_card(folder).root / 'card.json'
