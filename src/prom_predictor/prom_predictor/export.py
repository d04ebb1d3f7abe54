"""`export`: turn a training checkpoint into a shipped model folder — safetensors weights, ONNX, and the model card.

    export --checkpoint /work/runs/prom_net_traj/checkpoint.pt --out models/prom_net_paper \
           --evaluation docs/results/prom_net_trajectory.json

The ONNX graph takes `frames` float32 (batch, n_in, C, H, W) in [0, 1] and returns `predicted` float32
(batch, n_out, C, H, W) in [0, 1] and `latent` float32 (batch, *latent_shape), the encoder state after the last input
frame; the batch axis is dynamic. The card records shapes, dtypes, value ranges, the sha256 of both files, the
parameter and FLOP counts, how the model was trained and (with --evaluation) its evaluation table.
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import warnings
from pathlib import Path
from typing import Any

import torch
from prom_common.cli import run_cli
from safetensors.torch import save_file

from prom_predictor.errors import ConfigError
from prom_predictor.model import build_model, config_from_dict, count_flops, count_params
from prom_predictor.model_card import ModelCard, TensorSpec, load_card, sha256_file
from prom_predictor.train import load_checkpoint

WEIGHTS = 'weights.safetensors'
ONNX = 'model.onnx'
OPSET = 17


def export_onnx(model: torch.nn.Module, path: Path, n_in: int, channels: int, height: int, width: int) -> None:
    model.eval()
    example = torch.rand(1, n_in, channels, height, width)
    # The TorchScript-based exporter: the recurrences unroll into a static graph (n_in + n_out steps), which ONNX
    # Runtime runs without loops; only the batch axis stays symbolic. torch calls this exporter legacy; it is used
    # because its graph is checked against torch here (test_export, and the shipped model's test), not for speed.
    with warnings.catch_warnings():
        warnings.simplefilter('ignore', DeprecationWarning)
        torch.onnx.export(model, (example,), str(path), input_names=['frames'], output_names=['predicted', 'latent'],
                          dynamic_axes={'frames': {0: 'batch'}, 'predicted': {0: 'batch'}, 'latent': {0: 'batch'}},
                          opset_version=OPSET, dynamo=False)


def build_card(name: str, state: dict[str, Any], model: torch.nn.Module, evaluation: dict[str, Any]) -> ModelCard:
    arch = state['arch']
    data = dict(state['data'])
    manifest = Path(data['root']) / 'manifest.json'
    if manifest.is_file():  # pins the exact dataset the weights came from
        data['manifest_sha256'] = sha256_file(manifest)
    latent_shape = _latent_shape(model, arch)
    n_in, n_out, c, h, w = arch['n_in'], arch['n_out'], arch['channels'], arch['height'], arch['width']
    return ModelCard(
        id=name, name=name, arch=arch, n_in=n_in, n_out=n_out, height=h, width=w, channels=c,
        frame_period=float(data['frame_period']), latent_shape=latent_shape, weights=WEIGHTS, onnx=ONNX,
        inputs=[TensorSpec('frames', ['batch', n_in, c, h, w], 'float32', [0.0, 1.0])],
        outputs=[TensorSpec('predicted', ['batch', n_out, c, h, w], 'float32', [0.0, 1.0]),
                 TensorSpec('latent', ['batch', *latent_shape], 'float32', [-1.0, 1.0])],
        training={'data': data, 'seed': state['seed'], 'epochs': state['epoch'], 'steps': state['step'],
                  'batch': state['batch'], 'lr': state['lr'], 'optimizer': 'RMSprop', 'loss': 'mse',
                  'train_windows': state.get('train_windows'), 'world_size': state.get('world_size', 1),
                  'wall_time_s': round(state['wall_s'], 1), 'commands': state.get('commands', [])},
        params=count_params(model), flops=count_flops(model, n_in, c, h, w), evaluation=evaluation)


def _latent_shape(model: torch.nn.Module, arch: dict[str, Any]) -> list[int]:
    with torch.no_grad():
        _, latent = model(torch.zeros(1, arch['n_in'], arch['channels'], arch['height'], arch['width']))
    return list(latent.shape[1:])


def export(checkpoint: Path, out: Path, name: str, evaluation: dict[str, Any]) -> ModelCard:
    state = load_checkpoint(checkpoint)
    try:
        cfg = config_from_dict(state['arch'])
    except (KeyError, ValueError) as e:
        raise ConfigError(f'{checkpoint} is not a prom_predictor training checkpoint: {e}') from None
    if getattr(cfg, 'motion', False):
        raise ConfigError(f'{checkpoint} is conditioned on motion: the ONNX export and the node do not take '
                          'motion inputs yet; evaluate it from the checkpoint')
    model = build_model(cfg)
    model.load_state_dict(state['model'])
    model.eval()
    # Build the whole model folder beside its destination and swap it in at the end, so a crash mid-export never
    # leaves weights and a card that disagree (the node would refuse them).
    out.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f'.{out.name}.', dir=out.parent))
    try:
        save_file({k: v.contiguous() for k, v in model.state_dict().items()}, str(staging / WEIGHTS),
                  metadata={'arch': json.dumps(state['arch'])})
        export_onnx(model, staging / ONNX, cfg.n_in, cfg.channels, cfg.height, cfg.width)
        card = build_card(name, state, model, evaluation)
        card.root = staging
        card.record_files()
        card.save(staging / 'card.json')
        load_card(staging)  # read back: the card on disk is valid and its hashes match
        for f in staging.iterdir():
            f.chmod(0o644)
        staging.chmod(0o755)  # mkdtemp makes it 0700; a model folder is readable by every user, like an install
        if out.exists():
            retired = Path(tempfile.mkdtemp(prefix=f'.{out.name}.old.', dir=out.parent))
            out.rename(retired / out.name)
            staging.rename(out)
            shutil.rmtree(retired)
        else:
            staging.rename(out)
    finally:
        if staging.exists():
            shutil.rmtree(staging)
    return load_card(out)


def main(argv: list[str] | None = None) -> int:
    return run_cli(_main, argv)


def _main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog='export', description=__doc__.split('\n')[0])
    p.add_argument('--checkpoint', required=True, help='a train run\'s checkpoint.pt')
    p.add_argument('--out', required=True, help='model folder to write (card.json, weights, ONNX)')
    p.add_argument('--name', default='', help='model name (default: the folder name)')
    p.add_argument('--evaluation', action='append', default=[], metavar='JSON',
                   help='evaluate output to record in the card (repeat for several splits)')
    args = p.parse_args(argv)
    evaluation: dict[str, Any] = {}
    for path in args.evaluation:
        try:
            result = json.loads(Path(path).read_text())
        except (OSError, json.JSONDecodeError) as e:
            raise ConfigError(f'cannot read evaluation {path}: {e}') from None
        evaluation[result.get('split', Path(path).stem)] = result
    out = Path(args.out)
    card = export(Path(args.checkpoint), out, args.name or out.name, evaluation)
    print(f'{card.id}: {card.params:,} parameters, {card.flops / 1e9:.2f} GFLOP per prediction → {out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
