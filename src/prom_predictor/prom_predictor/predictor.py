"""The predictor the node drives, in plain Python: images in, windows to inference, predictions and health out.

It owns everything the node counts and measures (input counters, rates, latencies, the online self-evaluation, the
last errors) and, for a conditioned model, what it is conditioned on (`conditioning.EgoConditioning`), and builds the
diagnostic status from them, as `mpc_planner.planner.MpcPlanner` does for the planner; the node only turns messages
and parameters into calls on it and its results back into messages.
"""
from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from prom_common.camera import MOUNTING
from prom_common.diagnostics import OK, WARN, LatencyStats

from prom_predictor.conditioning import Conditions, EgoConditioning
from prom_predictor.config import PredictorConfig
from prom_predictor.errors import ConditioningError, ConfigError
from prom_predictor.inference import MODEL_FREE, Backend
from prom_predictor.model_card import ModelCard
from prom_predictor.self_eval import HealthInputs, RateMeter, SelfEvaluator, health, hold_last
from prom_predictor.stream import (
    BadFrame,
    FrameStream,
    InputCounters,
    LatestWindowMailbox,
    Pixels,
    PredictionScheduler,
    Window,
    decode_compressed_pixels,
    decode_pixels,
    to_model_input,
)


@dataclass(frozen=True)
class Problem:
    """Something the node should warn about (throttled per `kind`)."""
    kind: str
    text: str


FUTURE_TOLERANCE = 1.0   # s an image's stamp may run ahead of the node's clock (unsynchronised clocks)


class OnlinePredictor:
    def __init__(self, config: PredictorConfig, card: ModelCard, backend: Backend, backend_choice: str = '') -> None:
        if config.max_gap < card.frame_period:
            raise ConfigError(gap_problem(config.max_gap, card))
        self.config, self.card, self.backend = config, card, backend
        self.backend_choice = backend_choice  # open_backend's line: auto's timings, or an unchecked backend's warning
        self.stream = FrameStream(card.n_in, card.frame_period, config.max_gap)
        self.conditioning = EgoConditioning(card, config.motion_timeout, mounting(config))
        self.counters = InputCounters()
        self.mailbox = LatestWindowMailbox()
        self.scheduler = PredictionScheduler(self.mailbox, config.predict_rate)
        self._reset_stats(config.stats_window)
        self.input_rate, self.prediction_rate = RateMeter(), RateMeter()
        self.predictions = 0
        self.held_last = np.zeros(card.n_out, dtype=bool)   # horizons the last prediction held from the last frame
        self.backend_error = ''
        self.publish_error, self.publish_errors = '', 0
        self.last_image = float('-inf')         # node time of the newest image
        self.frame_id = ''                       # of the newest accepted image
        self._dropped_before = self._held_before = self._lost_before = 0

    # --- images in (the subscription's thread) ---------------------------------------------------------------------
    def on_image(self, encoding: str, height: int, width: int, step: int, data: bytes | bytearray | memoryview,
                 is_bigendian: bool, stamp_ns: int, frame_id: str, now: float) -> Problem | None:
        """One camera image: decoded, resampled onto the model's frame grid, a full window offered to inference."""
        return self._take(lambda: decode_pixels(encoding, height, width, step, data, is_bigendian,
                                               self.config.float_max), stamp_ns, frame_id, now)

    def on_compressed(self, format: str, data: bytes | bytearray | memoryview, stamp_ns: int, frame_id: str,
                      now: float) -> Problem | None:
        """One CompressedImage (image_transport's `compressed`): decoded by OpenCV, then as `on_image`; one that
        does not decode is dropped and counted (`compressed`)."""
        return self._take(lambda: decode_compressed_pixels(format, data, self.config.float_max), stamp_ns, frame_id,
                          now)

    def _take(self, decode: Callable[[], Pixels], stamp_ns: int, frame_id: str, now: float) -> Problem | None:
        received = time.monotonic()
        self.counters.received += 1
        self.input_rate.tick(now)
        self.last_image = now
        card, cfg = self.card, self.config
        try:
            ahead = stamp_ns / 1e9 - now
            if ahead > FUTURE_TOLERANCE:   # it would look like every later image came from the past
                raise BadFrame('future', f'stamped {ahead:.3f} s ahead of this node\'s clock: do the camera and '
                               'this node use the same clock (use_sim_time)?')
            pixels = decode()   # checked now; converted to a model frame only if it fills a tick
            result = self.stream.push(stamp_ns, lambda: to_model_input(pixels, card.channels, card.height, card.width))
        except BadFrame as e:
            self.counters.dropped[e.kind] += 1
            return Problem(e.kind, f'dropped an image ({e.kind}): {e}')
        except Exception as e:  # noqa: BLE001 - whatever else an odd image trips, the node must not stop on input
            self.counters.dropped['other'] += 1
            return Problem('other', f'dropped an image (other): {type(e).__name__}: {e}')
        self.counters.accepted += 1
        self.frame_id = frame_id
        for tick in result.ticks:
            self.counters.held += tick.held
            if cfg.self_evaluation and not tick.held:
                self.evaluator.observe(tick.epoch, tick.index, tick.frame)
        if result.window is not None:
            self.scheduler.offer(dataclasses.replace(result.window, received=received))
        if result.reset:
            self.counters.resets += 1
            return Problem('reset', f'buffer reset: {result.reset}')
        return None

    # --- inference (its own thread) --------------------------------------------------------------------------------
    def infer(self, window: Window) -> tuple[np.ndarray, np.ndarray, Conditions] | Problem:
        """(predicted (1, n_out, C, H, W), latent, the conditions it was given) of a window, or the Problem that
        stopped it."""
        start = time.monotonic()
        try:
            conditions = self.conditioning.conditions(window.frames, window.stamps_ns)
        except ConditioningError as e:
            return Problem('camera_info', f'no prediction: {e}')
        try:
            # a model of frames alone is called as before: predict(frames)
            given = {} if conditions.motion is None else {'motion': conditions.motion, 'base': conditions.base}
            predicted, latent = self.backend.predict(window.frames, **given)
            if not (np.isfinite(predicted).all() and np.isfinite(latent).all()):
                raise ValueError('the model returned NaN or inf')
        except Exception as e:  # noqa: BLE001 - a failing model is reported in diagnostics, the node goes on
            self.backend_error = f'{type(e).__name__}: {e}'
            return Problem('inference', f'prediction failed: {self.backend_error}')
        self.inference_latency.add(time.monotonic() - start)
        return predicted, latent, conditions

    def fallback(self, window: Window, predicted: np.ndarray, conditions: Conditions) -> tuple[np.ndarray, np.ndarray]:
        """What goes out, and the (n_out,) horizons held from the last frame: with `fallback_to_copy_last`, where
        copy-last has scored better than the model (self-evaluation), the newest input frame (for a conditioned
        model its ego-warped `base`, copy-last for a moving camera) replaces the model's. `published` still gets the
        model's own frames, so that the model keeps being scored and takes those horizons back when it does better."""
        cfg = self.config
        held = np.zeros(predicted.shape[1], dtype=bool)
        if cfg.fallback_to_copy_last and cfg.self_evaluation:
            held = self.evaluator.fallback_horizons(cfg.fallback_min_scores)
        self.held_last = held
        last = window.frames[0, -1] if conditions.base is None else conditions.base[0]
        return hold_last(predicted[0], held, last)[None], held

    def published(self, window: Window, predicted: np.ndarray, now: float) -> None:
        """A prediction went out: counted, timed from its newest image's arrival, queued for self-evaluation (scored
        by `self_evaluate`)."""
        self.end_to_end_latency.add(time.monotonic() - window.received)
        self.backend_error = ''
        self.predictions += 1
        self.prediction_rate.tick(now)
        if self.config.self_evaluation:
            self.evaluator.add_prediction(window.epoch, window.index, predicted[0], window.frames[0, -1])

    def self_evaluate(self) -> Problem | None:
        """The frames that came since the last call scored against the predictions of their ticks (the node calls it
        while it waits for the next window; frames not scored yet wait for the next call, up to 4 · n_out of them)."""
        if not self.config.self_evaluation:
            return None
        try:
            self.evaluator.score()
        except Exception as e:  # noqa: BLE001 - reported in diagnostics; predicting goes on
            return Problem('self_evaluation', f'self-evaluation failed: {type(e).__name__}: {e}')
        return None

    def encode_ahead(self, window: Window, conditions: Conditions) -> Problem | None:
        """After a window's prediction went out, a backend that can (onnxruntime_ahead) encodes the frames that the
        next window starts with, so that only the rest is left when its last frame comes. Only when each window is
        predicted as it completes (`predict_rate` 0): on a timer, the next window predicted is not the next one."""
        ahead = getattr(self.backend, 'encode_ahead', None)
        if ahead is None or self.config.predict_rate > 0:
            return None
        try:
            ahead(window.frames, conditions.motion)
        except Exception as e:  # noqa: BLE001 - the next window then runs both parts, where a real fault shows
            return Problem('encode_ahead', f'encoding ahead failed (the next window runs whole): '
                           f'{type(e).__name__}: {e}')
        return None

    def publish_failed(self, error: Exception | None) -> Problem | None:
        """After each publication attempt: None when it went out, else the error, reported in diagnostics."""
        if error is None:
            self.publish_error = ''
            return None
        self.publish_error, self.publish_errors = f'{type(error).__name__}: {error}', self.publish_errors + 1
        return Problem('publish', f'publishing a prediction failed: {self.publish_error}')

    # --- settings --------------------------------------------------------------------------------------------------
    def reconfigure(self, config: PredictorConfig, changed: set[str], backend: Backend | None = None,
                    backend_choice: str = '') -> None:
        self.config = config
        if backend is not None:
            self.backend, self.backend_choice = backend, backend_choice
        self.stream.max_gap = config.max_gap
        self.scheduler.rate = config.predict_rate
        self.conditioning.motion_timeout = config.motion_timeout
        if changed & set(MOUNTING):
            self.conditioning.set_mounting(mounting(config))
        if 'stats_window' in changed:
            self._reset_stats(config.stats_window)

    def _reset_stats(self, window: int) -> None:
        self.evaluator = SelfEvaluator(self.card.n_out, window)
        self.inference_latency, self.end_to_end_latency = LatencyStats(window), LatencyStats(window)

    # --- diagnostics -----------------------------------------------------------------------------------------------
    def health(self, now: float) -> tuple[int, str, list[tuple[str, str]]]:
        """(level, message, key/values) of the diagnostic status; 'recently' counts run from the previous call."""
        cfg, c = self.config, self.counters
        dropped, lost = sum(c.dropped.values()), c.lost_in_transport or 0   # lost: None where the RMW cannot tell
        scores = self.evaluator.all_means() if cfg.self_evaluation else {}
        (ssim, psnr), (copy_ssim, copy_psnr) = scores.get('model', ([], [])), scores.get('copy_last', ([], []))
        inf, e2e = self.inference_latency, self.end_to_end_latency
        status = health(HealthInputs(
            model_id=self.card.id, backend=self.backend.name, backend_choice=self.backend_choice,
            input_rate=self.input_rate.rate(now), prediction_rate=self.prediction_rate.rate(now),
            since_last_image=now - self.last_image,
            input_timeout=cfg.input_timeout, buffered=len(self.stream.ring_buffer), n_in=self.card.n_in,
            received=c.received, lost_in_transport=c.lost_in_transport, accepted=c.accepted, dropped=dict(c.dropped),
            resets=c.resets, held=c.held,
            skipped=self.mailbox.skipped, predictions=self.predictions,
            inference_p50=inf.percentile(50), inference_p99=inf.percentile(99),
            end_to_end_p50=e2e.percentile(50), end_to_end_p99=e2e.percentile(99), ssim=ssim, psnr=psnr,
            copy_last_ssim=copy_ssim, copy_last_psnr=copy_psnr,
            backend_error=self.backend_error, publish_error=self.publish_error, publish_errors=self.publish_errors,
            dropped_recently=dropped - self._dropped_before, held_recently=c.held - self._held_before,
            lost_recently=lost - self._lost_before,
            fallback=[bool(f) for f in self.held_last] if cfg.fallback_to_copy_last and cfg.self_evaluation else None))
        self._dropped_before, self._held_before, self._lost_before = dropped, c.held, lost
        level, message, values = status
        hits = getattr(self.backend, 'hits', None)   # onnxruntime_ahead: predictions that found their first part done
        if hits is not None:
            values = [*values, ('windows_encoded_ahead', str(hits))]
        warning, conditioning = self.conditioning.health()
        if warning and level == OK:
            level, message = WARN, warning
        return level, message, [*values, *conditioning]


def mounting(config: PredictorConfig) -> tuple[float, float, float]:
    return config.camera_height, config.camera_pitch, config.camera_x_offset


def gap_problem(max_gap: float, card: ModelCard) -> str:
    return (f"parameter 'max_gap': {max_gap:g} s is shorter than the model's frame period "
            f'{card.frame_period:g} s, so every frame would reset the buffer; use at least that')


def switch_problem(running: str, new: str) -> str:
    """Why the backend cannot change from `running` to `new` at run time ('' when it can): a model-free backend
    runs on the frame contract of the model_free parameters, a model backend on its card's, fixed at start-up."""
    if (running in MODEL_FREE) == (new in MODEL_FREE):
        return ''
    return (f"parameter 'backend': cannot switch from {running} to {new} at run time (one needs a model, the other "
            f'runs without one, on other frame settings): restart the node with backend:={new}')
