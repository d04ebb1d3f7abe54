"""`train`: fit PROM-Net (or the FC-LSTM baseline) to raw video, no labels: the next n_out frames are the target.

    train --data /work/data/paper --split trajectory --arch prom_net --epochs 4 --out /work/runs/prom_net_traj

One loop, top to bottom: data → model → RMSProp (lr 1e-3, batch 64, MSE, as the paper) → forward, loss, step. The
validation loss is measured at step 0, every --checkpoint-every steps and at every epoch end; the checkpoint carries
the architecture config and is written atomically then and on SIGINT/SIGTERM (`--resume` continues at the exact
batch), and `best.pt` beside it holds the weights of the lowest validation loss. `--fine-tune CARD` starts from a
shipped model's weights and architecture.
Multi-GPU: `torchrun --nproc_per_node N -m prom_predictor.train ...`
(DistributedSampler, DDP, rank 0 writes and logs; nccl on CUDA, gloo on CPU); as in nanoGPT the loss stays on the
device and is synchronised once per log interval, which is also when a stop request reaches every process."""
from __future__ import annotations

import argparse
import dataclasses
import math
import os
import shlex
import signal
import sys
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any, cast

import torch
import torch.distributed as dist
from prom_common.cli import run_cli
from torch import nn
from torch.utils.data.distributed import DistributedSampler

from prom_predictor.baselines import flow_base
from prom_predictor.data import (
    DEFAULT_HELD_OUT_GOAL,
    SPLITS,
    DataSpec,
    WindowSource,
    bases_of,
    batch_of,
    data_source,
    load_splits,
    make_windows,
    motion_of,
    to_unit,
)
from prom_predictor.errors import ConfigError
from prom_predictor.model import (
    ARCHS,
    OUTPUTS,
    FcLstmConfig,
    PromNet,
    PromNetConfig,
    build_model,
    config_from_dict,
    count_params,
    load_model,
)
from prom_predictor.model_card import ModelCard, load_card

CHECKPOINT = 'checkpoint.pt'   # the latest state, for --resume
BEST = 'best.pt'               # the same format, at the lowest validation loss so far: what export takes from a run
METRICS_HEADER = 'step,epoch,loss,lr,wall_s,val_loss\n'


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog='train', description=__doc__.split('\n')[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument('--data', help='footage: a folder the footage reader reads (videos, image folders, the ARM '
                     'layout of prom_sim generate)')
    src.add_argument('--synthetic', type=int, metavar='N', help='N moving-squares clips instead (smoke tests)')
    p.add_argument('--topic', default='', help="the bags' image topic, raw or its /compressed (default: each bag's "
                   'only one)')
    p.add_argument('--split', choices=SPLITS, default='auto',
                   help='trajectory: test on --test-fraction of the videos; time: on the last --test-fraction of '
                   'every video; goal: train on three goals, test on --held-out-goal; auto: trajectory when that is '
                   'at least one video, else time')
    p.add_argument('--test-fraction', type=float, default=DataSpec.test_fraction,
                   help='of the videos (trajectory) or of every video (time) held out for testing')
    p.add_argument('--val-fraction', type=float, default=DataSpec.val_fraction,
                   help='of the training part held out for validation: by video when that is at least one video, '
                   'else by time blocks within every video (0: no validation, no best.pt)')
    p.add_argument('--held-out-goal', default=','.join(map(str, DEFAULT_HELD_OUT_GOAL)), help='x,y in metres')
    p.add_argument('--split-seed', type=int, default=0, help='seed of the by-video splits and validation blocks')
    p.add_argument('--fine-tune', metavar='CARD', default='',
                   help="start from a model card's weights; its architecture (and, unless given, frame period) "
                   'is taken, and --arch/--size/--rgb/--n-in/... must agree with it when given')
    p.add_argument('--arch', choices=sorted(ARCHS), default='prom_net')
    p.add_argument('--width-mult', type=float, default=1.0, help='PROM-Net channel multiplier')
    p.add_argument('--output', choices=OUTPUTS, default=PromNetConfig.output,
                   help="PROM-Net output layer: 'composite' (mask over the last frame) or 'frame' (the paper's)")
    p.add_argument('--motion', action='store_true',
                   help="PROM-Net conditioned on the camera robot's motion (measured, then planned; the ego preset's "
                   'manifest has it, a still camera is zero motion)')
    p.add_argument('--ego-warp', action='store_true',
                   help='with --motion (implied): composite each predicted frame against the last frame warped by '
                   "the planned ego-motion through the manifest's camera model (prom_predictor.ego_warp)")
    p.add_argument('--flow-base', action='store_true',
                   help='composite each predicted frame against the last frame extrapolated by optical flow '
                   '(prom_predictor.baselines.flow_extrapolation) instead of the last frame itself; with --fine-tune '
                   "it may be added to a card without it (its weights, the mask's bias set to trust the flow)")
    p.add_argument('--flow-pairs', type=int, default=None, metavar='N',
                   help="with a flow base: average its flow over the last frame against each of the N before it (per "
                   f'frame; default {PromNetConfig.flow_pairs}); with --fine-tune it replaces the card\'s')
    p.add_argument('--calibrate-mask', action='store_true',
                   help="with --fine-tune: fit only a gain and a shift per horizon on the composite mask's logit "
                   '(2 × n_out numbers), every weight of the card frozen and in eval mode; an lr near 1e-2 suits')
    p.add_argument('--hidden', type=int, default=FcLstmConfig.hidden, help='FC-LSTM hidden units')
    p.add_argument('--rgb', action='store_true', help='colour frames (3 channels) instead of grey')
    p.add_argument('--size', type=int, default=64, help='frame height = width in pixels')
    p.add_argument('--n-in', type=int, default=10)
    p.add_argument('--n-out', type=int, default=10)
    p.add_argument('--frame-period', type=float, default=0.1, help='seconds between model frames')
    p.add_argument('--train-step', type=int, default=1, help='source frames between training-window starts')
    p.add_argument('--epochs', type=int, default=1, help='passes over the training windows')
    p.add_argument('--steps', type=int, default=0, help='stop after this many optimiser steps in all (0: no limit)')
    p.add_argument('--batch', type=int, default=64, help='global batch (split over DDP processes)')
    p.add_argument('--lr', type=float, default=1e-3)
    p.add_argument('--rmsprop-alpha', type=float, default=0.9,
                   help="RMSProp decay (0.9: Keras's default; the paper names no framework)")
    p.add_argument('--mover-weight', type=float, default=0.0,
                   help='weight the squared error 1 + W where the true frame differs from the last frame (with '
                        '--ego-warp: from it warped by the ego-motion) by more than --mover-threshold; 0: plain MSE. '
                        'The validation loss is the same objective')
    p.add_argument('--mover-threshold', type=float, default=0.05, help='grey-level change (0-1) that counts as moved')
    p.add_argument('--base-relative', type=float, default=0.0, metavar='EPS',
                   help="weight each predicted frame's error by EPS / (EPS + the base's MSE on it): error relative to "
                   'doing nothing (the last frame; with --ego-warp it warped), so the near horizons count as much '
                   'as the far; 0: off. The validation loss is the same objective')
    p.add_argument('--clip-grad-norm', type=float, default=1.0, help='0 disables')
    p.add_argument('--seed', type=int, default=0, help='weights and data order')
    p.add_argument('--out', required=True, help='run folder: checkpoint, metrics.csv, TensorBoard events')
    p.add_argument('--resume', action='store_true', help='continue from <out>/checkpoint.pt')
    p.add_argument('--device', default='auto', help='auto (CUDA when present), cpu, cuda, cuda:1 ...')
    p.add_argument('--threads', type=int, default=2, help='CPU threads for torch')
    p.add_argument('--cache-dir', default='', help='where the footage reader caches decoded, resized frames')
    p.add_argument('--log-every', type=int, default=10, help='steps between log lines')
    p.add_argument('--checkpoint-every', type=int, default=100,
                   help='steps between validations and checkpoints besides epoch ends and stops (0: those only), so '
                   'a killed run loses at most this many')
    return p


def given_options(argv: list[str]) -> set[str]:
    """The options `argv` sets itself, as argparse dests (not those left at their defaults)."""
    probe = build_parser()
    for action in probe._actions:
        action.default = argparse.SUPPRESS
    return set(vars(probe.parse_args(argv)))


# train's options that a fine-tuned card fixes: option dest -> the card's value
def _card_settings(card: ModelCard) -> dict[str, Any]:
    arch = card.arch
    wanted: dict[str, Any] = {'arch': arch.get('arch', 'prom_net'), 'size': card.height, 'rgb': card.channels == 3,
                              'n_in': card.n_in, 'n_out': card.n_out}
    return wanted | {k: arch[k] for k in ('width_mult', 'output', 'motion', 'hidden') if k in arch}


def fine_tune_card(args: argparse.Namespace, given: set[str]) -> ModelCard:
    """The card `--fine-tune` names (its files' hashes checked). The options it fixes are set from it on `args`; one
    the command line gives otherwise is an error. The frame period is the card's unless given."""
    card = load_card(args.fine_tune)
    if card.height != card.width:
        raise ConfigError(f'--fine-tune {args.fine_tune}: its frames are {card.width}×{card.height}; train makes '
                          'square ones (--size)')
    wanted = _card_settings(card)
    clashes = [f'--{k.replace("_", "-")} {getattr(args, k)} (the card has {v})' for k, v in wanted.items()
               if k in given and getattr(args, k) != v]
    if clashes:
        raise ConfigError(f'--fine-tune {card.name}: the command line asks for ' + ', '.join(clashes) +
                          '; drop these options (the card sets them) or train from scratch')
    for k, v in wanted.items():
        setattr(args, k, v)
    if 'frame_period' not in given:
        args.frame_period = card.frame_period
    return card


def parse_goal(text: str) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in text.split(','))
    except ValueError:
        raise ConfigError(f'--held-out-goal must be "x,y" in metres, got {text!r}') from None
    return x, y


def data_spec(args: argparse.Namespace) -> DataSpec:
    return DataSpec(root=args.data or f'synthetic:{args.synthetic}', split=args.split,
                    held_out_goal=parse_goal(args.held_out_goal), seed=args.split_seed,
                    test_fraction=args.test_fraction, val_fraction=args.val_fraction, height=args.size,
                    width=args.size, grey=not args.rgb, n_in=args.n_in, n_out=args.n_out,
                    frame_period=args.frame_period, train_step=args.train_step, cache_dir=args.cache_dir,
                    topic=args.topic)


def model_config(args: argparse.Namespace) -> PromNetConfig | FcLstmConfig:
    common: dict[str, Any] = dict(n_in=args.n_in, n_out=args.n_out, height=args.size, width=args.size,
                                  channels=3 if args.rgb else 1)
    if args.arch == 'fc_lstm':
        if args.flow_base or args.motion or args.ego_warp:
            raise ConfigError('--flow-base, --motion and --ego-warp are PROM-Net options (--arch prom_net)')
        return FcLstmConfig(hidden=args.hidden, **common)
    cfg = PromNetConfig(width_mult=args.width_mult, output=args.output, motion=args.motion or args.ego_warp,
                        ego_warp=args.ego_warp, flow_base=args.flow_base,
                        flow_pairs=PromNetConfig.flow_pairs if args.flow_pairs is None else args.flow_pairs, **common)
    try:
        cfg.validate()
    except ValueError as e:
        raise ConfigError(str(e)) from None
    return cfg


# The options that change a card's architecture and keep its weights: (config field, option, its "not given").
CALIBRATE_WHAT = '--calibrate-mask calibrates the mask of a composite PROM-Net card: pass --fine-tune CARD of one'
CARD_OVERRIDES = (('flow_base', '--flow-base', False), ('flow_pairs', '--flow-pairs', None),
                  ('mask_calibration', '--calibrate-mask', False))


def card_config(card: ModelCard, args: argparse.Namespace) -> PromNetConfig | FcLstmConfig:
    """The architecture of `card` (--fine-tune) with the command line's changes that keep its weights: a flow base
    added (--flow-base), the frame pairs of its flow (--flow-pairs), a calibration of its mask (--calibrate-mask)."""
    cfg = config_from_dict(card.arch)
    changes: dict[str, Any] = {}
    options = []
    for field, option, same in CARD_OVERRIDES:
        value = getattr(args, option[2:].replace('-', '_'))
        if value != same and value != getattr(cfg, field, same):   # what the card has already is no change
            changes[field] = value
            options.append(option)
    if not changes:
        return cfg
    if 'mask_calibration' in changes and not (isinstance(cfg, PromNetConfig) and cfg.output == 'composite'):
        raise ConfigError(CALIBRATE_WHAT)
    try:
        cfg = dataclasses.replace(cast(PromNetConfig, cfg), **changes)
        cfg.validate()
    except (TypeError, ValueError) as e:
        raise ConfigError(f'{" ".join(options)} on {args.fine_tune}: {e}') from None
    return cfg


def objective(pred: torch.Tensor, target: torch.Tensor, base: torch.Tensor, mover_weight: float = 0.0,
              threshold: float = 0.05, base_relative: float = 0.0) -> torch.Tensor:
    """Per-window loss (B,) of predicted frames (B, n_out, C, H, W): the MSE, or with `mover_weight` > 0 the squared
    error weighted 1 + mover_weight where the true frame differs from `base` (what doing nothing predicts: the last
    frame, or it warped by the ego-motion) by more than `threshold`. Those pixels are what moves on its own (and
    what the warp gets wrong); a crosser is a few per cent of them, so plain MSE learns to keep it nearly still.
    With `base_relative` = eps > 0 each predicted frame's error is then weighted eps / (eps + the base's MSE on that
    frame), detached: error relative to what doing nothing gets, so that the near horizons, where the last frame is
    nearly right and plain MSE hardly looks, weigh as much as the far ones."""
    error = (pred - target).square()
    if mover_weight > 0:
        error = error * (1.0 + mover_weight * ((target - base).abs() > threshold).to(error.dtype))
    if base_relative > 0:
        per_frame = error.flatten(2).mean(2)                                       # (B, n_out)
        base_mse = (base - target).detach().square().flatten(2).mean(2)           # (B, n_out), base broadcast
        return (per_frame * (base_relative / (base_relative + base_mse))).mean(1)
    return error.flatten(1).mean(1)


def pick_device(name: str) -> torch.device:
    if name == 'auto':
        return torch.device('cuda' if torch.cuda.is_available() else 'cpu')
    try:
        return torch.device(name)
    except RuntimeError:
        raise ConfigError(f'unknown --device {name!r}; use auto, cpu or cuda[:N]') from None


def save_checkpoint(path: Path, state: dict[str, Any]) -> None:
    """Atomic: a crash while writing leaves the previous checkpoint intact."""
    tmp = path.with_suffix('.tmp')
    torch.save(state, tmp)
    os.replace(tmp, path)


def trim_metrics(path: Path, step: int) -> None:
    """Drop the rows of metrics.csv after `step` (a run killed after its last checkpoint had logged them); a header
    of an older run without the validation column gets it."""
    if not path.is_file():
        return
    lines = path.read_text().splitlines(keepends=True)
    def logged(line: str) -> int:
        first = line.split(',', 1)[0]
        return int(first) if first.isdigit() else -1
    kept = [METRICS_HEADER] + [line for line in lines[1:] if 0 <= logged(line) <= step]
    path.write_text(''.join(kept))


def run_checkpoint(path: Path) -> Path:
    """The checkpoint `path` names: a file as it is; a run folder its best.pt (the lowest validation loss) when it
    has one, else its checkpoint.pt (the latest)."""
    if path.is_dir():
        return path / BEST if (path / BEST).is_file() else path / CHECKPOINT
    return path


def load_checkpoint(path: Path, missing_hint: str = "pass a train run's checkpoint.pt") -> dict[str, Any]:
    try:
        state: dict[str, Any] = torch.load(path, map_location='cpu', weights_only=True)
    except FileNotFoundError:
        raise ConfigError(f'no checkpoint at {path}: {missing_hint}') from None
    except Exception as e:  # a truncated or foreign file: say which, never unpickle arbitrary objects
        first = (str(e).strip().splitlines() or [''])[0][:200]
        raise ConfigError(f'cannot read checkpoint {path} (truncated, or not a train checkpoint): '
                          f'{type(e).__name__}: {first}') from None
    return state


class StopFlag:
    """Set by SIGINT/SIGTERM while training; the loop checkpoints and exits at the next batch boundary. The previous
    handlers come back on `restore()`."""

    def __init__(self) -> None:
        self.requested = False
        self._previous = {sig: signal.signal(sig, self._handle) for sig in (signal.SIGINT, signal.SIGTERM)}

    def _handle(self, signum: int, frame: Any) -> None:
        self.requested = True

    def restore(self) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


def main(argv: list[str] | None = None) -> int:
    return run_cli(_main, argv)


def _main(argv: list[str]) -> int:
    args = build_parser().parse_args(argv)
    card = fine_tune_card(args, given_options(argv)) if args.fine_tune else None
    distributed = int(os.environ.get('WORLD_SIZE', '1')) > 1
    device = pick_device(args.device)
    if distributed:
        rank, world = int(os.environ['RANK']), int(os.environ['WORLD_SIZE'])
        if device.type == 'cuda':
            device = torch.device('cuda', int(os.environ.get('LOCAL_RANK', '0')))
            torch.cuda.set_device(device)
        dist.init_process_group('nccl' if device.type == 'cuda' else 'gloo')
    else:
        rank, world = 0, 1
    try:
        return train(args, device, rank, world, argv, card)
    finally:
        if distributed:
            dist.destroy_process_group()


def train(args: argparse.Namespace, device: torch.device, rank: int, world: int, argv: list[str],
          card: ModelCard | None = None) -> int:
    if args.batch % world:
        raise ConfigError(f'--batch {args.batch} does not split evenly over {world} processes')
    if device.type == 'cpu':
        torch.set_num_threads(args.threads)
        torch.set_flush_denormal(True)  # tiny gradients of saturated gates as denormals slow CPUs many times over
    out = Path(args.out)
    ckpt_path, best_path = out / CHECKPOINT, out / BEST
    spec = data_spec(args)
    cfg = card_config(card, args) if card is not None else model_config(args)
    adds_flow_base = card is not None and getattr(cfg, 'flow_base', False) and not card.arch.get('flow_base', False)
    if args.calibrate_mask and card is None:
        raise ConfigError(CALIBRATE_WHAT)
    state: dict[str, Any] | None = None
    if args.resume:
        state = load_checkpoint(ckpt_path, 'nothing to resume; drop --resume to start afresh')
        cfg = config_from_dict(state['arch'])  # the checkpoint's architecture wins over the command line's
    elif ckpt_path.exists():
        raise ConfigError(f'{ckpt_path} exists: pass --resume to continue it, or choose another --out')
    is_main = rank == 0
    log = print if is_main else (lambda *a, **k: None)

    # ---- data: windows of n_in + n_out frames, uint8 in memory; validation out of the training part --------------
    splits = load_splits(spec, args.synthetic)
    spec = dataclasses.replace(spec, split=splits.split)   # 'auto' as resolved
    source = make_windows(splits.train, spec, spec.train_step)
    val_source = make_windows(splits.val, spec, spec.test_step) if splits.val else None
    data_record = spec.to_json() | {'source': data_source(spec, args.synthetic), 'val_by': splits.val_by,
                                    'videos_per_part': splits.counts}
    per_rank = args.batch // world
    # The sampler only needs len(); it yields window indices, shuffled by (seed, epoch), this process's share.
    sampler: DistributedSampler[int] = DistributedSampler(range(len(source)), num_replicas=world, rank=rank,  # type: ignore[arg-type]
                                                          shuffle=True, seed=args.seed)
    batches_per_epoch = len(sampler) // per_rank
    if batches_per_epoch == 0:
        raise ConfigError(f'{len(source)} training windows cannot fill one batch of {args.batch}; '
                          'lower --batch or --train-step, or add video')
    total_steps = args.epochs * batches_per_epoch
    if args.steps:
        total_steps = min(total_steps, args.steps)

    # ---- model and optimiser -----------------------------------------------------------------------------------
    torch.manual_seed(args.seed)
    model = build_model(cfg).to(device)
    if args.calibrate_mask:   # the card's weights frozen: only how far the mask is trusted per horizon is fitted
        model.requires_grad_(False)
        for p in cast(PromNet, model).calibration_parameters():
            p.requires_grad_(True)
    opt = torch.optim.RMSprop([p for p in model.parameters() if p.requires_grad], lr=args.lr,
                              alpha=args.rmsprop_alpha)
    step, epoch, batch_in_epoch, wall_s = 0, 0, 0, 0.0
    best_val, best_step = math.inf, -1
    commands = []
    fine_tuned_from = None
    if card is not None:
        fine_tuned_from = {'name': card.name, 'id': card.id, 'weights_sha256': card.files.get(card.weights, '')}
    if state is not None:
        model.load_state_dict(state['model'])
        opt.load_state_dict(state['optimizer'])
        step, epoch, batch_in_epoch, wall_s = state['step'], state['epoch'], state['batch_in_epoch'], state['wall_s']
        best_val, best_step = state.get('best_val_loss', math.inf), state.get('best_step', -1)
        commands = list(state.get('commands', []))
        fine_tuned_from = state.get('fine_tuned_from', fine_tuned_from)
        log(f'resumed {ckpt_path} at step {step} (epoch {epoch}, batch {batch_in_epoch})')
    elif card is not None:
        missing, unexpected = model.load_state_dict(load_model(card).state_dict(), strict=False)
        if unexpected or set(missing) - {'mask_gain', 'mask_shift'}:   # only a calibration the card lacks is new
            raise ConfigError(f'--fine-tune {card.name}: its weights do not fit (missing {sorted(missing)}, '
                              f'unexpected {sorted(unexpected)})')
        if adds_flow_base:
            cast(PromNet, model).trust_base()   # a new flow base: start as the flow does, as from scratch
        log(f'fine-tuning {card.id} ({args.fine_tune})')
    commands.append(shlex.join(['train', *argv]))
    net: nn.Module = model
    training_mode = not args.calibrate_mask   # calibrating, the frozen weights' batch statistics stay as trained
    if world > 1:
        net = nn.parallel.DistributedDataParallel(model, device_ids=[device.index] if device.type == 'cuda' else None)

    def snapshot() -> dict[str, Any]:
        return {'model': model.state_dict(), 'optimizer': opt.state_dict(), 'arch': asdict(cfg),
                'data': data_record, 'step': step, 'epoch': epoch, 'batch_in_epoch': batch_in_epoch,
                'total_steps': total_steps, 'wall_s': wall_s, 'seed': args.seed, 'batch': args.batch,
                'lr': args.lr, 'world_size': world, 'commands': commands, 'train_windows': len(source),
                'val_windows': len(val_source) if val_source is not None else 0, 'best_val_loss': best_val,
                'best_step': best_step, 'fine_tuned_from': fine_tuned_from}

    def checkpoint() -> None:
        if is_main:
            out.mkdir(parents=True, exist_ok=True)
            save_checkpoint(ckpt_path, snapshot())

    def forward(batch_source: WindowSource, idx: list[int], module: nn.Module) -> torch.Tensor:
        """The objective on windows `idx`, one value per window (B,): the MSE of the predicted future frames,
        with --mover-weight the error where the scene changed beyond the base weighted up."""
        x = to_unit(batch_of(batch_source, idx)).to(device, non_blocking=True)  # (B, n_in + n_out, C, H, W)
        conditions = {'motion': motion_of(batch_source, idx).to(device)} if getattr(cfg, 'motion', False) else {}
        base = x[:, cfg.n_in - 1:cfg.n_in]   # what doing nothing predicts: the last frame
        if getattr(cfg, 'ego_warp', False):   # the last frame warped along the plan: what the mask keeps
            base = conditions['base'] = bases_of(batch_source, idx, x[:, :cfg.n_in], conditions['motion'])
        elif getattr(cfg, 'flow_base', False):   # the last frame extrapolated by optical flow: what the mask keeps
            base = conditions['base'] = torch.from_numpy(flow_base(cfg, x[:, :cfg.n_in].cpu().numpy())).to(device)
        pred, _ = module(x[:, :cfg.n_in], **conditions)
        return objective(pred, x[:, cfg.n_in:], base, args.mover_weight, args.mover_threshold, args.base_relative)

    def validate() -> float:
        """Mean MSE over every validation window (each process scores its share), the model in eval mode. A new
        lowest is written to best.pt, before checkpoint.pt records it as the best so far."""
        nonlocal best_val, best_step
        assert val_source is not None
        model.eval()
        total = torch.zeros(2, device=device, dtype=torch.float64)   # sum of per-window MSE, windows
        mine = list(range(rank, len(val_source), world))
        with torch.no_grad():
            for start in range(0, len(mine), per_rank):
                losses = forward(val_source, mine[start:start + per_rank], model)
                total[0] += losses.sum().double()
                total[1] += len(losses)
        if world > 1:
            dist.all_reduce(total)
        net.train(training_mode)
        loss = float(total[0] / total[1])
        if loss < best_val:
            best_val, best_step = loss, step
            if is_main:
                out.mkdir(parents=True, exist_ok=True)
                save_checkpoint(best_path, snapshot())
        return loss

    writer = csv_file = None
    if is_main:
        out.mkdir(parents=True, exist_ok=True)
        if state is None:
            best_path.unlink(missing_ok=True)   # a killed run's, from before its first checkpoint
        from torch.utils.tensorboard import SummaryWriter

        writer = SummaryWriter(str(out / 'tb'), purge_step=step or None)
        if state is not None:
            trim_metrics(out / 'metrics.csv', step)   # rows logged after the checkpoint are logged again
        new_csv = not (out / 'metrics.csv').exists() or state is None
        csv_file = open(out / 'metrics.csv', 'w' if new_csv else 'a', newline='')
        if new_csv:
            csv_file.write(METRICS_HEADER)

    def log_row(loss: float | None, val: float | None) -> None:
        if is_main:
            assert writer is not None and csv_file is not None
            if loss is not None:
                writer.add_scalar('train/mse', loss, step)
            if val is not None:
                writer.add_scalar('val/mse', val, step)
            csv_file.write(f'{step},{epoch},{"" if loss is None else f"{loss:.6g}"},{args.lr},{wall_s:.1f},'
                           f'{"" if val is None else f"{val:.6g}"}\n')
            csv_file.flush()

    val_note = (f'{len(val_source)} validation windows (by {splits.val_by})' if val_source is not None
                else 'no validation')
    log(f'{cfg.arch}: {count_params(model):,} parameters; {splits.split} split, {len(source)} training windows, '
        f'{val_note}; {batches_per_epoch} batches of {args.batch} per epoch, {total_steps} steps, device {device}, '
        f'world {world}')
    if val_source is not None and state is None:
        start_val = validate()   # the starting point: a fine-tuned card's own loss; best.pt until training beats it
        log_row(None, start_val)
        log(f'step 0 val mse {start_val:.5f}', flush=True)

    stop = StopFlag()
    from tqdm import tqdm

    bar = tqdm(total=total_steps, initial=step, disable=not is_main, mininterval=30, file=sys.stderr, desc=cfg.arch)
    running, n_running = torch.zeros((), device=device), 0   # loss summed on the device since the last log line
    net.train(training_mode)
    interrupted = False
    try:
        while step < total_steps and not interrupted:
            sampler.set_epoch(epoch)  # same order for every process and on resume
            order = list(sampler)
            while batch_in_epoch < batches_per_epoch and step < total_steps:
                t0 = time.monotonic()
                idx = order[batch_in_epoch * per_rank:(batch_in_epoch + 1) * per_rank]
                loss = forward(source, idx, net).mean()
                opt.zero_grad(set_to_none=True)
                loss.backward()
                if args.clip_grad_norm > 0:
                    nn.utils.clip_grad_norm_(model.parameters(), args.clip_grad_norm)
                opt.step()
                step += 1
                batch_in_epoch += 1
                wall_s += time.monotonic() - t0
                running += loss.detach()
                n_running += 1
                bar.update(1)
                val: float | None = None
                if val_source is not None and (step == total_steps or batch_in_epoch == batches_per_epoch or (
                        args.checkpoint_every > 0 and step % args.checkpoint_every == 0)):
                    val = validate()
                    log(f'step {step} val mse {val:.5f} (best {best_val:.5f} at step {best_step})', flush=True)
                if step % args.log_every == 0 or step == total_steps:
                    # The one wait for the device per log interval; under DDP one all_reduce, on the training device
                    # (NCCL takes no CPU tensors), gives the mean loss over processes and whether any must stop.
                    sync = torch.stack([running / n_running, torch.tensor(float(stop.requested), device=device)])
                    if world > 1:
                        dist.all_reduce(sync)
                    total_loss, stop_votes = sync.tolist()
                    mean = total_loss / world
                    running.zero_()
                    n_running = 0
                    if not math.isfinite(mean):
                        raise ConfigError(f'loss became {mean} by step {step}; lower --lr or keep --clip-grad-norm')
                    log_row(mean, val)
                    log(f'step {step}/{total_steps} epoch {epoch} mse {mean:.5f} '
                        f'{wall_s / max(step, 1):.2f} s/step', flush=True)
                    if stop_votes > 0:   # every process stops at the same batch
                        interrupted = True
                        break
                else:
                    if val is not None:
                        log_row(None, val)
                    if world == 1 and stop.requested:   # alone, stopping needs no sync: at the next batch
                        interrupted = True
                        break
                if args.checkpoint_every > 0 and step % args.checkpoint_every == 0 and step < total_steps:
                    checkpoint()   # mid-epoch too: a SIGKILL or a power cut loses at most checkpoint_every steps
            if not interrupted and batch_in_epoch >= batches_per_epoch:
                epoch, batch_in_epoch = epoch + 1, 0
            checkpoint()
            if world > 1:
                dist.barrier()   # no process exits (and has the launcher stop the others) before rank 0 has written it
            if is_main:
                log(f'checkpoint {ckpt_path}: step {step}, epoch {epoch}', flush=True)
    finally:
        bar.close()
        stop.restore()
    if writer is not None and csv_file is not None:
        writer.close()
        csv_file.close()
    if best_step >= 0:
        log(f'best validation mse {best_val:.5f} at step {best_step}: {best_path}')
    if interrupted:
        log(f'interrupted: checkpoint written at step {step}; continue with --resume')
        return 130
    return 0


if __name__ == '__main__':
    sys.exit(main())
