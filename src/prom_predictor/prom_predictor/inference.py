"""Inference backends: run one model card's prediction on a window of frames. Plain Python (no rclpy).

A backend takes `frames` float32 (1, n_in, C, H, W) in [0, 1] and returns `predicted` float32 (1, n_out, C, H, W)
and `latent` float32 (1, *latent_shape), the ONNX contract of the model card. Backends are registered by name; the
ONNX Runtime one never imports torch. `load_backend` checks at start-up, with one prediction on a blank window, that
the model serves exactly what its card promises, so a mismatch is a clear error before the first camera frame.
"""
from __future__ import annotations

import importlib
import math
import os
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np

from prom_predictor.errors import ModelCardError
from prom_predictor.model_card import ModelCard

INPUT, OUTPUTS = 'frames', ('predicted', 'latent')
DEFAULT_LOADER = 'prom_predictor.model:load_model'
# A card is data: its loader may only name code of these packages (the test fixture model lives in prom_testing).
LOADER_PACKAGES = ('prom_predictor', 'prom_testing')


class Backend(Protocol):
    name: str

    def predict(self, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """frames (1, n_in, C, H, W) → (predicted (1, n_out, C, H, W), latent (1, *latent_shape)), float32."""
        ...


class OnnxRuntimeBackend:
    name = 'onnxruntime'

    def __init__(self, card: ModelCard, threads: int) -> None:
        import onnxruntime as ort

        if not card.onnx:
            raise ModelCardError(f'model card {card.root / "card.json"} has no ONNX file: run '
                                 '`ros2 run prom_predictor export` or use backend:=torch')
        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        # Idle worker threads sleep instead of spinning: on a robot's small CPU the other nodes need those cycles.
        options.add_session_config_entry('session.intra_op.allow_spinning', '0')
        try:
            self._session = ort.InferenceSession(str(card.onnx_path), options, providers=['CPUExecutionProvider'])
        except Exception as e:  # noqa: BLE001 - onnxruntime raises its own untyped errors for a bad file
            raise ModelCardError(f'ONNX Runtime cannot load {card.onnx_path}: {e}') from None
        inputs = [i.name for i in self._session.get_inputs()]
        outputs = [o.name for o in self._session.get_outputs()]
        if inputs != [INPUT] or not set(OUTPUTS) <= set(outputs):
            raise ModelCardError(f'{card.onnx_path} takes {inputs} and returns {outputs}; the node needs input '
                                 f"'{INPUT}' and outputs {list(OUTPUTS)} (re-export the model)")

    def predict(self, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        predicted, latent = self._session.run(list(OUTPUTS), {INPUT: frames})
        return predicted, latent


class TorchBackend:
    name = 'torch'

    def __init__(self, card: ModelCard, threads: int) -> None:
        # Idle OpenMP threads sleep instead of spinning (read once, when torch loads): with spinning, 2 threads on a
        # busy 2-core machine measured 5-10x slower than 1 (scripts/bench/predictor_latency.py).
        os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')
        import torch  # only this backend pays for importing torch

        torch.set_num_threads(threads)
        self._torch = torch
        module_name, _, function = card.arch.get('loader', DEFAULT_LOADER).partition(':')
        if module_name.split('.')[0] not in LOADER_PACKAGES or '.' not in module_name or not function:
            raise ModelCardError(f"model card {card.root / 'card.json'}: arch.loader {card.arch.get('loader')!r} must "
                                 "name a function of the prom_predictor package as 'prom_predictor.<module>:<name>'")
        try:
            load: Callable[[ModelCard], Any] = getattr(importlib.import_module(module_name), function)
        except (ImportError, AttributeError) as e:
            raise ModelCardError(f'torch backend: cannot import {module_name}:{function} ({e}); '
                                 'use backend:=onnxruntime') from None
        self._model = load(card)

    def predict(self, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        with self._torch.inference_mode():
            predicted, latent = self._model(self._torch.from_numpy(frames))
        return predicted.numpy(), latent.numpy()


BACKENDS: dict[str, Callable[[ModelCard, int], Backend]] = {
    OnnxRuntimeBackend.name: OnnxRuntimeBackend,
    TorchBackend.name: TorchBackend,
}


def window_shape(card: ModelCard) -> tuple[int, int, int, int, int]:
    return (1, card.n_in, card.channels, card.height, card.width)


def load_backend(name: str, card: ModelCard, threads: int) -> Backend:
    """The named backend for `card`, checked by one prediction on a blank window; ModelCardError if it does not
    serve what the card says (frame size, channels, horizon, latent shape) or produces non-finite values."""
    if name not in BACKENDS:
        raise ModelCardError(f"unknown backend {name!r}; choose one of {', '.join(BACKENDS)}")
    backend = BACKENDS[name](card, threads)
    where = f'{name} backend for {card.root / "card.json"}'
    try:
        predicted, latent = backend.predict(np.zeros(window_shape(card), np.float32))
    except Exception as e:  # noqa: BLE001 - a model that cannot run a window of the card's size is a card mismatch
        raise ModelCardError(f'{where}: the model cannot run a window of shape {window_shape(card)} '
                             f'(card and model disagree): {e}') from None
    want = (1, card.n_out, card.channels, card.height, card.width)
    if tuple(predicted.shape) != want:
        raise ModelCardError(f'{where}: the model predicts shape {tuple(predicted.shape)}, the card promises {want}')
    if latent.size != math.prod(card.latent_shape):
        raise ModelCardError(f'{where}: the latent has shape {tuple(latent.shape)}, the card promises '
                             f'{card.latent_shape}')
    if not (np.isfinite(predicted).all() and np.isfinite(latent).all()):
        raise ModelCardError(f'{where}: the model returns non-finite values on a blank window')
    return backend
