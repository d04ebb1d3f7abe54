"""Inference backends: run one model card's prediction on a window of frames. Plain Python (no rclpy).

A backend takes `frames` float32 (1, n_in, C, H, W) in [0, 1] and returns `predicted` float32 (1, n_out, C, H, W)
and `latent` float32 (1, *latent_shape), the ONNX contract of the model card. A card with `conditioning` also needs
`motion` float32 (1, n_in + n_out, 2), the robot's (v m/s, w rad/s) measured at each input frame then planned to each
predicted one, and for an ego-warp model `base` float32 (1, n_out, C, H, W), the last frame warped to each predicted
frame's planned pose (prom_predictor.ego_warp); a backend refuses to run such a model without them. A flow-base
model's `base` (the frames extrapolated by optical flow) is made by the backend itself from the frames
(ConditioningError), and a model without conditioning ignores them. Backends are registered by name; none
but `torch` imports torch. `load_backend` checks at start-up, with one prediction on a blank window, that the model
serves exactly what its card promises, so a mismatch is a clear error before the first camera frame.
`choose_backend` is `backend:=auto`: it times the backends whose accuracy the card vouches for on this CPU and keeps
the fastest. Which backend wins depends on the CPU (vector width, int8 dot-product instructions), so it is measured
where the node runs instead of being fixed here; docs/prom_predictor.md has the figures for this project's machine.
A model-free backend (`optical_flow`) runs on a card made from the node's frame parameters (`model_free_card`), with
no files, and returns an empty latent: latent_shape [] and latent of shape (1, 0).
"""
from __future__ import annotations

import importlib
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from prom_predictor.baselines import flow_base
from prom_predictor.errors import ConditioningError, ModelCardError
from prom_predictor.model_card import ModelCard

OUTPUTS = ('predicted', 'latent')
AHEAD_ONNX = ('encode_ahead.onnx', 'finish.onnx')   # onnxruntime_ahead: the graph cut after n_in - 1 encoder steps
STATES = ('enc1_h', 'enc1_c', 'enc2_h', 'enc2_c')   # what its first part hands the second
DEFAULT_LOADER = 'prom_predictor.model:load_model'
# A card is data: its loader may only name code of these packages (the test fixture model lives in prom_testing).
LOADER_PACKAGES = ('prom_predictor', 'prom_testing')


class Backend(Protocol):
    name: str

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None, base: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
        """frames (1, n_in, C, H, W) → (predicted (1, n_out, C, H, W), latent (1, *latent_shape)), float32; motion
        and base as the card's `conditioning` asks (ignored without it)."""
        ...


def model_inputs(card: ModelCard, frames: np.ndarray, motion: np.ndarray | None = None,
                 base: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """The inputs of the card's model by name, frames first, then what it is conditioned on; ConditioningError when
    one it needs is missing or has the wrong shape."""
    batch = len(frames)
    wanted = {'motion': (batch, card.n_in + card.n_out, 2),
              'base': (batch, card.n_out, card.channels, card.height, card.width)}
    if base is None and card.base_from_frames:   # a flow base is made here, from the frames, for every backend
        base = flow_base(card, frames)
    given = {'motion': motion, 'base': base}
    feed = {'frames': frames}
    for name in card.input_names[1:]:
        value = given[name]
        if value is None or tuple(value.shape) != wanted[name]:
            what = card.conditioning[name].get('summary', name)
            got = 'none' if value is None else f'shape {tuple(value.shape)}'
            raise ConditioningError(f'model {card.id} is conditioned on {name} ({what}): it needs {name} of shape '
                                    f'{wanted[name]}, got {got}')
        feed[name] = np.ascontiguousarray(value, np.float32)
    return feed


REFERENCE = 'onnxruntime'  # float32 ONNX Runtime: every other backend's accuracy is measured against it
AUTO = 'auto'
# The accuracy gate (evaluate.accuracy_gate): at every horizon, mean SSIM and PSNR on the held-out split this close to
# REFERENCE's, or `auto` never picks the backend.
SSIM_TOLERANCE, PSNR_TOLERANCE_DB = 0.002, 0.3


class OnnxRuntimeBackend:
    name = 'onnxruntime'

    def __init__(self, card: ModelCard, threads: int, spinning: bool = False, path: Any = None) -> None:
        """`spinning` and `path` (another ONNX file of the same contract) are for benchmarks."""
        if not card.onnx and path is None:
            raise ModelCardError(f'model card {card.root / "card.json"} has no ONNX file: run '
                                 '`ros2 run prom_predictor export` or use backend:=torch')
        self._card = card
        self._session = _ort_session(path or card.onnx_path, threads, card.input_names, spinning)

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None, base: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
        predicted, latent = self._session.run(list(OUTPUTS), model_inputs(self._card, frames, motion, base))
        return predicted, latent


class OnnxRuntimeInt8Backend(OnnxRuntimeBackend):
    """The convolutions in int8 (static QDQ quantisation calibrated on training windows, written by `export`)."""
    name = 'onnxruntime_int8'

    def __init__(self, card: ModelCard, threads: int, spinning: bool = False, path: Any = None) -> None:
        self._card = card
        self._session = _ort_session(path or card.path(_backend_file(card, self.name, '.onnx')), threads,
                                     card.input_names, spinning)


class OnnxRuntimeAheadBackend:
    """float32 ONNX Runtime on the graph cut after the encoder's first n_in − 1 steps (export's AHEAD_ONNX; the
    same function to float32 rounding). `encode_ahead`, called with the window just predicted, runs the first part
    on its newest n_in − 1 frames, with which the next window starts, while the node waits for that window's last
    frame; `predict` then runs only the second part when its first frames (and motion rows) are those, else both.
    The latency from a window's last frame to its prediction is the second part's."""
    name = 'onnxruntime_ahead'

    def __init__(self, card: ModelCard, threads: int, spinning: bool = False, path: Any = None) -> None:
        self._card, self._states = card, list(STATES)
        files = [card.path(_backend_file(card, self.name, suffix)) for suffix in AHEAD_ONNX]
        self._first = _ort_session(files[0], threads, [n for n in card.input_names if n != 'base'], spinning,
                                   outputs=STATES)
        self._second = _ort_session(files[1], threads, [*STATES, *card.input_names], spinning)
        self._ahead: tuple[dict[str, np.ndarray], list[np.ndarray]] | None = None   # (first inputs, their states)
        self.hits = 0   # predictions that ran only the second part

    def encode_ahead(self, frames: np.ndarray, motion: np.ndarray | None = None) -> None:
        """Run the first part for the window after `frames` (1, n_in, C, H, W) (and its `motion`): on frames[:, 1:]."""
        first = self._first_inputs(frames[:, 1:], None if motion is None else motion[:, 1:self._card.n_in])
        first = {k: v.copy() for k, v in first.items()}   # the key is ours: a caller reusing its buffers cannot move it
        self._ahead = first, self._first.run(self._states, first)

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None, base: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
        feed = model_inputs(self._card, frames, motion, base)
        n = self._card.n_in - 1
        first = self._first_inputs(feed['frames'][:, :n], feed['motion'][:, :n] if 'motion' in feed else None)
        if self._ahead is not None and first.keys() == self._ahead[0].keys() and all(
                np.array_equal(v, self._ahead[0][k]) for k, v in first.items()):
            states = self._ahead[1]
            self.hits += 1
        else:
            states = self._first.run(self._states, first)
        second = {**dict(zip(self._states, states, strict=True)), **feed, 'frames': feed['frames'][:, n:]}
        if 'motion' in feed:
            second['motion'] = feed['motion'][:, n:]
        predicted, latent = self._second.run(list(OUTPUTS), second)
        return predicted, latent

    def _first_inputs(self, frames: np.ndarray, motion: np.ndarray | None) -> dict[str, np.ndarray]:
        first = {'frames': np.ascontiguousarray(frames, np.float32)}
        if 'motion' in self._card.input_names:
            if motion is None:
                raise ConditioningError(f'model {self._card.id} is conditioned on motion: pass it to encode_ahead')
            first['motion'] = np.ascontiguousarray(motion, np.float32)
        return first


def _ort_session(path: Any, threads: int, inputs: list[str], spinning: bool = False,
                 outputs: tuple[str, ...] = OUTPUTS) -> Any:
    import onnxruntime as ort

    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    # Idle worker threads sleep instead of spinning: on a robot's small CPU the other nodes need those cycles
    # (scripts/bench/predictor_latency.py measures both; `spinning` is there for it).
    options.add_session_config_entry('session.intra_op.allow_spinning', '1' if spinning else '0')
    try:
        session = ort.InferenceSession(str(path), options, providers=['CPUExecutionProvider'])
    except Exception as e:  # noqa: BLE001 - onnxruntime raises its own untyped errors for a bad file
        raise ModelCardError(f'ONNX Runtime cannot load {path}: {e}') from None
    _check_names(path, inputs, [i.name for i in session.get_inputs()], [o.name for o in session.get_outputs()],
                 outputs)
    return session


def _check_names(path: Any, wanted: list[str], inputs: list[str], outputs: list[str],
                 needed: tuple[str, ...] = OUTPUTS) -> None:
    """The file takes the inputs its card names (frames, then what the model is conditioned on) and returns the
    outputs the node reads."""
    if inputs != wanted or not set(needed) <= set(outputs):
        raise ModelCardError(f'{path} takes {inputs} and returns {outputs}; its card needs inputs {wanted} and '
                             f'outputs {list(needed)} (re-export the model)')


def _backend_file(card: ModelCard, backend: str, suffix: str) -> str:
    """The card's file for `backend` ending in `suffix`; ModelCardError saying how to make it when there is none."""
    for rel in card.backend_files(backend):
        if rel.endswith(suffix):
            return rel
    raise ModelCardError(f'model card {card.root / "card.json"} has no {suffix} file for backend {backend}: '
                         're-export the model with `ros2 run prom_predictor export` (the int8 model needs --data; '
                         "onnxruntime_ahead's cut graph, a PROM-Net's, is written since 2026-12-24), or choose "
                         'another backend')


class OpenVinoBackend:
    """OpenVINO's CPU plugin on the IR `export` converts from the float32 ONNX (model.xml + model.bin), float32."""
    name = 'openvino'

    def __init__(self, card: ModelCard, threads: int) -> None:
        xml = card.path(_backend_file(card, self.name, '.xml'))
        try:
            import openvino as ov
        except ImportError as e:
            raise ModelCardError(f'backend openvino: {e} (pip install openvino, pinned in requirements.txt)') from None
        try:
            compiled = ov.Core().compile_model(str(xml), 'CPU', {
                'INFERENCE_NUM_THREADS': threads, 'PERFORMANCE_HINT': 'LATENCY',
                # float32 everywhere: on CPUs with bf16 or fp16 units OpenVINO would otherwise lower the precision
                'INFERENCE_PRECISION_HINT': 'f32'})
        except Exception as e:  # noqa: BLE001 - OpenVINO raises RuntimeError subclasses of its own
            raise ModelCardError(f'OpenVINO cannot load {xml}: {e}') from None
        _check_names(xml, card.input_names, [i.any_name for i in compiled.inputs],
                     [o.any_name for o in compiled.outputs])
        self._card = card
        self._request = compiled.create_infer_request()
        self._outputs = [compiled.output(name) for name in OUTPUTS]

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None, base: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
        out = self._request.infer(model_inputs(self._card, frames, motion, base))
        # copies: the request reuses its output buffers on the next call, and callers keep predictions around
        predicted, latent = (np.array(out[port]) for port in self._outputs)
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
        self._card = card

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None, base: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
        inputs = {k: self._torch.from_numpy(x) for k, x in model_inputs(self._card, frames, motion, base).items()}
        with self._torch.inference_mode():
            predicted, latent = self._model(**inputs)
        return predicted.numpy(), latent.numpy()


class OpticalFlowBackend:
    """No model: prom_predictor.baselines.OpticalFlow (the evaluation baseline itself), and no latent."""
    name = 'optical_flow'

    def __init__(self, card: ModelCard, threads: int) -> None:
        import cv2

        from prom_predictor.baselines import OpticalFlow

        cv2.setNumThreads(threads)
        self._flow = OpticalFlow(card.n_out)

    def predict(self, frames: np.ndarray, motion: np.ndarray | None = None, base: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
        return self._flow.predict(frames), np.zeros((len(frames), 0), np.float32)


BACKENDS: dict[str, Callable[[ModelCard, int], Backend]] = {
    OnnxRuntimeBackend.name: OnnxRuntimeBackend,
    OnnxRuntimeInt8Backend.name: OnnxRuntimeInt8Backend,
    OnnxRuntimeAheadBackend.name: OnnxRuntimeAheadBackend,
    OpenVinoBackend.name: OpenVinoBackend,
    TorchBackend.name: TorchBackend,
    OpticalFlowBackend.name: OpticalFlowBackend,
}
# Backends that need no model file: they run on `model_free_card`, whose frame contract comes from parameters.
MODEL_FREE = (OpticalFlowBackend.name,)
# What `auto` may time: not torch, which runs the same float32 graph as the reference, eagerly, about twice as slowly
# wherever it was measured, and whose import alone costs seconds and hundreds of MB.
AUTO_CANDIDATES = (OnnxRuntimeBackend.name, OnnxRuntimeAheadBackend.name, OnnxRuntimeInt8Backend.name,
                   OpenVinoBackend.name)


def window_before(frames: np.ndarray) -> np.ndarray:
    """A window one tick before `frames` (B, n_in, ...): its newest n_in − 1 frames are their first (the oldest
    stands in twice). `OnnxRuntimeAheadBackend.encode_ahead` of it readies `predict(frames)`, as in the node."""
    return np.concatenate([frames[:, :1], frames[:, :-1]], axis=1)


def window_shape(card: ModelCard) -> tuple[int, int, int, int, int]:
    return (1, card.n_in, card.channels, card.height, card.width)


def blank_conditions(card: ModelCard) -> dict[str, np.ndarray]:
    """Standing still: zero motion, and the (blank) last frame as every warped one, for what the card needs; a flow
    base is left to the backend, which makes it from the frames as it will on every window."""
    shapes = {'motion': (1, card.n_in + card.n_out, 2), 'base': (1, card.n_out, card.channels, card.height, card.width)}
    return {name: np.zeros(shapes[name], np.float32) for name in card.input_names[1:]
            if not (name == 'base' and card.base_from_frames)}


def model_free_card(backend: str, n_in: int, n_out: int, frame_period: float, width: int, height: int,
                    channels: int) -> ModelCard:
    """The card a model-free backend runs on: the frame contract only (no files), an empty latent, id = the
    backend's name (what Prediction.model_id and the diagnostics then say)."""
    return ModelCard(id=backend, name=backend, arch={}, n_in=n_in, n_out=n_out, height=height, width=width,
                     channels=channels, frame_period=frame_period, latent_shape=[], weights='', onnx='',
                     training={'note': f'no model: {backend} needs no training'})


def latent_size(latent_shape: list[int]) -> int:
    """Values a latent of this shape holds: 0 for the empty shape [] (no latent)."""
    return math.prod(latent_shape) if latent_shape else 0


def load_backend(name: str, card: ModelCard, threads: int) -> Backend:
    """The named backend for `card`, checked by one prediction on a blank window; ModelCardError if it does not
    serve what the card says (frame size, channels, horizon, latent shape) or produces non-finite values."""
    if name not in BACKENDS:
        raise ModelCardError(f"unknown backend {name!r}; choose one of {', '.join(BACKENDS)} (or {AUTO})")
    backend = BACKENDS[name](card, threads)
    if card.base_from_frames:   # its optical flow runs on the backend's threads too
        import cv2

        cv2.setNumThreads(threads)
    where = f'{name} backend for {card.root / "card.json"}'
    try:
        predicted, latent = backend.predict(np.zeros(window_shape(card), np.float32), **blank_conditions(card))
    except Exception as e:  # noqa: BLE001 - a model that cannot run a window of the card's size is a card mismatch
        raise ModelCardError(f'{where}: the model cannot run a window of shape {window_shape(card)} '
                             f'(card and model disagree): {e}') from None
    want = (1, card.n_out, card.channels, card.height, card.width)
    if tuple(predicted.shape) != want:
        raise ModelCardError(f'{where}: the model predicts shape {tuple(predicted.shape)}, the card promises {want}')
    if latent.size != latent_size(card.latent_shape):
        raise ModelCardError(f'{where}: the latent has shape {tuple(latent.shape)}, the card promises '
                             f'{card.latent_shape}')
    if not (np.isfinite(predicted).all() and np.isfinite(latent).all()):
        raise ModelCardError(f'{where}: the model returns non-finite values on a blank window')
    return backend


def accuracy_verdict(card: ModelCard, name: str) -> str:
    """'' when `auto` may choose backend `name` for this card, else why not. The reference is the model itself; any
    other backend needs the card's record that it passed the accuracy gate on held-out data (written by `export`)."""
    if name == REFERENCE:
        return ''
    accuracy = card.backends.get(name, {}).get('accuracy')
    if not accuracy:
        return 'no accuracy measured on held-out data (export with --data)'
    if not accuracy.get('passed'):
        return (f"outside the accuracy gate (SSIM {accuracy.get('worst_ssim_delta')}, PSNR "
                f"{accuracy.get('worst_psnr_delta_db')} dB from float32 at its worst horizon)")
    return ''


@dataclass
class Selection:
    """What `choose_backend` found: the winner, every candidate's p50 in ms, and why the others were left out."""
    backend: Backend
    timings_ms: dict[str, float] = field(default_factory=dict)
    skipped: dict[str, str] = field(default_factory=dict)

    def summary(self) -> str:
        timed = ', '.join(f'{n} {t:.1f} ms' for n, t in sorted(self.timings_ms.items(), key=lambda kv: kv[1]))
        left = '; '.join(f'{n}: {why}' for n, why in self.skipped.items())
        return f'auto chose {self.backend.name} (p50 {timed})' + (f'; not timed: {left}' if left else '')


def open_backend(name: str, card: ModelCard, threads: int) -> tuple[Backend, str]:
    """The backend a `backend` parameter names (AUTO: chosen by `choose_backend`) and a line for the log: what auto
    measured, or why a backend named outright is not one the card's accuracy check vouches for ('' when it is)."""
    if name == AUTO:
        selection = choose_backend(card, threads)
        return selection.backend, selection.summary()
    backend = load_backend(name, card, threads)
    why = accuracy_verdict(card, name) if name in AUTO_CANDIDATES else ''
    return backend, f'{name} is not accuracy-checked for this model: {why}' if why else ''


def choose_backend(card: ModelCard, threads: int, rounds: int = 15, warmup: int = 3,
                   candidates: tuple[str, ...] = AUTO_CANDIDATES) -> Selection:
    """`backend:=auto`: load every candidate the card vouches for, time them on this CPU (interleaved, one run each
    per round, so a burst of load falls on all alike) and keep the fastest by median: the time from a window's last
    frame to its prediction, so onnxruntime_ahead's second part, its first having run on the window before. The
    reference always loads, so there is always a choice; about rounds × candidates predictions, 1-2 s for the shipped
    model."""
    loaded: dict[str, Backend] = {}
    skipped: dict[str, str] = {}
    for name in candidates:
        why = accuracy_verdict(card, name)
        if why:
            skipped[name] = why
            continue
        try:
            loaded[name] = load_backend(name, card, threads)
        except ModelCardError as e:
            if name == REFERENCE:
                raise
            skipped[name] = str(e)
    frames = np.random.default_rng(0).random(window_shape(card), dtype=np.float32)
    previous = window_before(frames)
    conditions = blank_conditions(card)
    times: dict[str, list[float]] = {name: [] for name in loaded}
    for round_ in range(warmup + rounds):
        for name, backend in loaded.items():
            if isinstance(backend, OnnxRuntimeAheadBackend):   # as in the node: the first part ran ahead
                backend.encode_ahead(previous, conditions.get('motion'))
            start = time.perf_counter()
            backend.predict(frames, **conditions)
            if round_ >= warmup:
                times[name].append(time.perf_counter() - start)
    timings = {name: round(float(np.median(t)) * 1000, 3) for name, t in times.items()}
    best = min(timings, key=lambda n: timings[n])
    return Selection(loaded[best], timings, skipped)
