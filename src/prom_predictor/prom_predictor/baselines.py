"""Frame predictors behind one small interface, so evaluation treats PROM-Net, FC-LSTM and copy-last alike.

A predictor maps input frames (B, n_in, C, H, W) float32 in [0, 1] to predicted frames (B, n_out, C, H, W) in [0, 1].
Baselines that need no training are in `BASELINES`, keyed by name; trained models come from a checkpoint or a model
card through `load_predictor`. Only the trained models import torch (when they are made), so the node can run the
optical-flow baseline as a backend (`backend:=optical_flow`) without it.
"""
from __future__ import annotations

import threading
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, cast

import numpy as np

from prom_predictor.errors import ConfigError

if TYPE_CHECKING:
    import torch


class Predictor(Protocol):
    name: str
    n_out: int

    # (B, n_in, C, H, W) -> (B, n_out, C, H, W); motion (B, n_in + n_out, 2): the camera robot's (v, w), measured then
    # planned (prom_predictor.data), used by a model conditioned on it and ignored by the others
    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None) -> np.ndarray: ...


class CopyLast:
    """The floor every predictor must beat: the future looks like the last frame seen."""

    def __init__(self, n_out: int = 10, name: str = 'copy_last') -> None:
        self.name, self.n_out = name, n_out

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None) -> np.ndarray:
        return np.repeat(frames[:, -1:], self.n_out, axis=1)


class OpticalFlow:
    """The practitioner's first try: dense optical flow (OpenCV DIS) between the last two frames, and the last frame
    warped along it k times for step k (the motion of each pixel held constant). `pairs` > 1 averages the flow per
    frame over the last frame against each of the `pairs` before it (scripts/bench/flow_variants.py measures it);
    `preset` is DIS's (ultrafast, fast, medium)."""

    PRESETS = ('ultrafast', 'fast', 'medium')

    def __init__(self, n_out: int = 10, name: str = 'optical_flow', pairs: int = 1, preset: str = 'ultrafast') -> None:
        import cv2

        if pairs < 1 or preset not in self.PRESETS:
            raise ConfigError(f'optical flow: pairs must be ≥ 1 and preset one of {", ".join(self.PRESETS)}')
        self.name, self.n_out, self.pairs = name, n_out, pairs
        self.cv2 = cv2
        self.flow = cv2.DISOpticalFlow_create(  # type: ignore[attr-defined]
            getattr(cv2, f'DISOPTICAL_FLOW_PRESET_{preset.upper()}'))

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None) -> np.ndarray:
        cv2 = self.cv2
        B, T, C, H, W = frames.shape
        pairs = min(self.pairs, T - 1)
        out = np.empty((B, self.n_out, C, H, W), np.float32)
        grid = np.stack(np.meshgrid(np.arange(W, dtype=np.float32), np.arange(H, dtype=np.float32)), axis=-1)
        for b in range(B):
            grey = [np.clip(f.mean(axis=0) * 255.0 + 0.5, 0, 255).astype(np.uint8) for f in frames[b, -1 - pairs:]]
            # flow from the last frame back to the one before: last(p) ≈ before(p + back(p)), so one frame on,
            # p shows what was at p + back(p) now; against the frame j back, per frame: divided by j
            back = sum(self.flow.calc(grey[-1], grey[-1 - j], None) / j for j in range(1, pairs + 1)) / pairs
            last = np.ascontiguousarray(frames[b, -1].transpose(1, 2, 0))             # (H, W, C)
            for k in range(self.n_out):   # one (H, W, 2) map: where each pixel of step k is read from
                warped = cv2.remap(last, grid + (k + 1) * back, None, cv2.INTER_LINEAR,
                                   borderMode=cv2.BORDER_REPLICATE)
                out[b, k] = warped.reshape(H, W, C).transpose(2, 0, 1)
        return out


_per_thread = threading.local()   # OpenCV DIS objects are not shared between threads


def flow_extrapolation(frames: np.ndarray, n_out: int, pairs: int = 1) -> np.ndarray:
    """OpticalFlow's prediction of frames (B, n_in, C, H, W), its flow averaged over `pairs` frame pairs: what a
    flow-base PROM-Net composites against (its `base` input, made from the frames by whoever runs the model: the
    backends, training, evaluation; the model's `flow_pairs`)."""
    flows = _per_thread.__dict__.setdefault('flows', {})   # one per (n_out, pairs): cards may differ in a thread
    flow = flows.get((n_out, pairs))
    if flow is None:
        flow = flows[n_out, pairs] = OpticalFlow(n_out, name='flow_base', pairs=pairs)
    return flow.predict(np.ascontiguousarray(frames, np.float32))


def flow_base(model: Any, frames: np.ndarray) -> np.ndarray:
    """The `base` input of a flow-base PROM-Net from its input frames (B, n_in, C, H, W) in [0, 1]; `model` is its
    PromNetConfig (training, evaluation, export) or its ModelCard (the backends): both say n_out and flow_pairs."""
    return flow_extrapolation(frames, model.n_out, model.flow_pairs)


class TorchPredictor:
    """A trained torch model (PROM-Net or FC-LSTM) whose forward returns (predicted, latent). A model with
    `ego_warp` also needs `warp`, the EgoWarp of the camera its frames come from."""

    def __init__(self, model: torch.nn.Module, n_out: int, name: str, params: int = 0) -> None:
        self.model = model.eval()
        self.name, self.n_out, self.params = name, n_out, params
        self.warp: Predictor | None = None

    @property
    def needs_warp(self) -> bool:
        return bool(getattr(getattr(self.model, 'cfg', None), 'ego_warp', False))

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None) -> np.ndarray:
        import torch

        conditions: dict[str, torch.Tensor] = {}
        cfg = getattr(self.model, 'cfg', None)
        if getattr(cfg, 'motion', False):
            if motion is None:
                raise ConfigError(f'{self.name} is conditioned on motion: score it on windows that carry it')
            conditions['motion'] = torch.from_numpy(np.ascontiguousarray(motion, np.float32))
        if getattr(cfg, 'ego_warp', False):
            if self.warp is None:
                raise ConfigError(f'{self.name} composites against the ego-warped frame: it needs the camera model')
            conditions['base'] = torch.from_numpy(np.ascontiguousarray(self.warp.predict(frames, motion), np.float32))
        elif getattr(cfg, 'flow_base', False):
            conditions['base'] = torch.from_numpy(flow_base(cfg, frames))
        with torch.no_grad():
            predicted, _ = self.model(torch.from_numpy(np.ascontiguousarray(frames, np.float32)), **conditions)
        return predicted.numpy()


class BackendPredictor:
    """A model card run by one inference backend (prom_predictor.inference), window by window at batch 1 as the node
    runs it, so that evaluation scores exactly what the node would publish. A card conditioned on the ego-warped
    frame also needs `warp`, the EgoWarp of the camera its frames come from."""

    def __init__(self, backend: Any, card: Any, name: str) -> None:
        self.backend, self.card, self.n_out, self.name = backend, card, card.n_out, name
        self.warp: Predictor | None = None

    @property
    def needs_warp(self) -> bool:
        return self.card.ego_warped

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None) -> np.ndarray:
        frames = np.ascontiguousarray(frames, np.float32)
        if self.needs_warp and self.warp is None:
            raise ConfigError(f'{self.name} composites against the ego-warped frame: it needs the camera model')
        out = []
        for b in range(len(frames)):
            window = frames[b:b + 1]
            moved = None if motion is None or not self.card.conditioning else motion[b:b + 1]
            base = self.warp.predict(window, moved) if self.needs_warp and self.warp is not None else None
            out.append(self.backend.predict(window, moved, base)[0])
        return np.concatenate(out)


BASELINES: dict[str, Callable[[int], Predictor]] = {
    'copy_last': lambda n_out: CopyLast(n_out),
    'optical_flow': lambda n_out: OpticalFlow(n_out),
}


def load_predictor(name: str, source: str) -> TorchPredictor:
    """A trained model from a train checkpoint, a run folder (its best.pt, else its checkpoint.pt), or a model card
    (card.json or its folder)."""
    from prom_predictor.model import build_model, config_from_dict, count_params, load_model
    from prom_predictor.model_card import load_card
    from prom_predictor.train import load_checkpoint, run_checkpoint

    path = Path(source)
    if (path.is_dir() and (path / 'card.json').is_file()) or path.suffix == '.json':
        model = load_model(load_card(path))
    elif (path := run_checkpoint(path)).is_file():
        state = load_checkpoint(path)
        model = build_model(config_from_dict(state['arch']))
        model.load_state_dict(state['model'])
    else:
        raise ConfigError(f'model {name}: {source} is neither a checkpoint nor a model card')
    n_out = int(cast(Any, model).cfg.n_out)
    return TorchPredictor(model, n_out, name, count_params(model))
