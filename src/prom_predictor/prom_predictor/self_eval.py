"""Online self-evaluation and health figures of the running predictor, in plain Python (no rclpy).

`SelfEvaluator` keeps each recent prediction until the real frames it was about arrive on the model's frame grid,
then scores it per horizon (SSIM, PSNR from prom_predictor.metrics), and copy-last (the prediction's newest input
frame, held) on the same frames, and keeps running means of both over the last `window` scores: whether the model
adds anything over doing nothing, per horizon. `fallback_horizons` turns that into where the node publishes copy-last
instead of the model (`fallback_to_copy_last`): the model's own predictions keep being scored, so it takes over
again once it does better. `health` turns all of it, with the latencies and rates of prom_common.diagnostics,
into the level, message and key/value pairs of one diagnostic status.
"""
from __future__ import annotations

import threading
from collections import deque
from dataclasses import dataclass, field

import numpy as np
from prom_common.diagnostics import ERROR, OK, WARN, RateMeter  # noqa: F401 - RateMeter: the node's import

from prom_predictor.metrics import Blurred, blurred, psnr, ssim_of

PSNR_CAP = 99.0  # dB: a perfect prediction has infinite PSNR; capped so that running means stay finite
SCORED = ('model', 'copy_last')  # what the evaluator scores, on the same frames


class SelfEvaluator:
    """Per-horizon SSIM/PSNR of predictions, and of copy-last, against the frames that later fill the ticks they
    predicted.

    `observe` only queues the frame (the subscription calls it and must stay fast); `score` does the work, on the
    inference thread while it waits for the next window, so that scoring holds up no prediction nor its subscribers
    (on a CPU too loaded to wait, just before the next window)."""

    def __init__(self, n_out: int, window: int) -> None:
        self.n_out = n_out
        # (epoch, base tick) -> (predicted (n_out, C, H, W), the newest input frame (C, H, W): copy-last's prediction,
        # filtered once for the n_out SSIMs it takes part in; None where frames are too small for SSIM)
        self._pending: dict[tuple[int, int], tuple[np.ndarray, np.ndarray, Blurred | None]] = {}
        self._observed: deque[tuple[int, int, np.ndarray]] = deque(maxlen=4 * n_out)  # frames not yet scored
        self._ssim = {name: [deque[float](maxlen=window) for _ in range(n_out)] for name in SCORED}
        self._psnr = {name: [deque[float](maxlen=window) for _ in range(n_out)] for name in SCORED}
        self._lock = threading.Lock()
        self.scored = 0

    def add_prediction(self, epoch: int, base_index: int, predicted: np.ndarray, newest: np.ndarray) -> None:
        """A prediction (n_out, C, H, W) made at tick `base_index` from a window whose newest frame is `newest`."""
        newest_blurred = blurred(newest) if min(newest.shape[-2:]) >= 11 else None
        with self._lock:
            self._pending[(epoch, base_index)] = (predicted, newest, newest_blurred)

    def observe(self, epoch: int, index: int, frame: np.ndarray) -> None:
        """The real frame (C, H, W) that filled tick `index`, to be scored against the predictions of that tick."""
        with self._lock:
            self._observed.append((epoch, index, frame))

    def score(self) -> None:
        """Score every queued frame against the pending predictions of its tick."""
        while True:
            with self._lock:
                if not self._observed:
                    return
                epoch, index, frame = self._observed.popleft()
                matched = []
                for (e, base) in list(self._pending):
                    horizon = index - base
                    if e != epoch or horizon > self.n_out:
                        del self._pending[(e, base)]  # from before a reset, or every horizon already seen
                    elif horizon >= 1:
                        predicted, newest, newest_blurred = self._pending[(e, base)]
                        matched.append((horizon, predicted[horizon - 1], newest, newest_blurred))
                        if horizon == self.n_out:
                            del self._pending[(e, base)]
            if matched:
                self._score(matched, frame)

    def _score(self, matched: list[tuple[int, np.ndarray, np.ndarray, Blurred | None]], frame: np.ndarray) -> None:
        """The M predictions of `frame` (C, H, W) matched, the model's and copy-last's: the frame is filtered once
        for all 2M SSIMs, and each newest input once for its n_out (as `metrics` computes: SSIM in float32, PSNR in
        float64)."""
        model = np.stack([p for _, p, _, _ in matched])   # (M, C, H, W)
        target = np.broadcast_to(np.asarray(frame), model.shape)
        if min(frame.shape[-2:]) >= 11:
            truth = blurred(target[0])
            last = [b for _, _, _, b in matched]
            copy_last = Blurred(*(np.stack([getattr(b, f) for b in last]) for f in ('pixels', 'mean', 'mean_sq')))
            ssims = [ssim_of(x, truth).mean(axis=1) for x in (blurred(model), copy_last)]   # mean over channels
            copy_pixels = copy_last.pixels
        else:
            ssims = [np.full(len(matched), np.nan)] * 2
            copy_pixels = np.stack([n for _, _, n, _ in matched])
        psnrs = [np.minimum(psnr(x, target), PSNR_CAP).mean(axis=1) for x in (model, copy_pixels)]
        with self._lock:
            for name, s_of, p_of in zip(SCORED, ssims, psnrs, strict=True):
                for (horizon, *_), s, p in zip(matched, s_of, p_of, strict=True):
                    self._ssim[name][horizon - 1].append(float(s))
                    self._psnr[name][horizon - 1].append(float(p))
            self.scored += len(matched)

    def means(self, of: str = 'model') -> tuple[list[float], list[float]]:
        """Running mean SSIM and PSNR per horizon 1..n_out of the model's predictions (of='copy_last': of
        copy-last's on the same frames); NaN where nothing was scored yet."""
        with self._lock:
            return self._means(of)

    def all_means(self) -> dict[str, tuple[list[float], list[float]]]:
        """`means` of the model and of copy-last, read together (so over exactly the same frames)."""
        with self._lock:
            return {name: self._means(name) for name in SCORED}

    def fallback_horizons(self, min_scores: int) -> np.ndarray:
        """(n_out,) bool: the horizons where, over at least `min_scores` scores, the model's mean SSIM is below
        copy-last's (PSNR where the frames are too small for SSIM): there copy-last is the better prediction."""
        with self._lock:
            counts = [len(d) for d in self._ssim['model']]
            (model_ssim, model_psnr), (copy_ssim, copy_psnr) = self._means('model'), self._means('copy_last')
        ssim_known = ~np.isnan(model_ssim) & ~np.isnan(copy_ssim)
        worse = np.where(ssim_known, np.less(model_ssim, copy_ssim), np.less(model_psnr, copy_psnr))
        return worse & (np.array(counts) >= min_scores)

    def _means(self, of: str) -> tuple[list[float], list[float]]:
        # sum() over the deques' floats: np.mean would first copy each into an array, forty times a prediction
        return ([sum(d) / len(d) if d else float('nan') for d in self._ssim[of]],
                [sum(d) / len(d) if d else float('nan') for d in self._psnr[of]])


def hold_last(predicted: np.ndarray, held: np.ndarray, last: np.ndarray) -> np.ndarray:
    """`predicted` (n_out, C, H, W) with the `held` horizons replaced by `last`: the newest input frame (C, H, W),
    or per horizon (n_out, C, H, W) for a conditioned model's ego-warped base."""
    if not held.any():
        return predicted
    out = predicted.copy()
    out[held] = last if last.ndim == predicted.ndim - 1 else last[held]
    return out


def beats(model_ssim: list[float], copy_last_ssim: list[float]) -> list[str]:
    """Per horizon, whether the model's mean SSIM is above copy-last's on the same frames: 'yes', 'no', or
    'unknown' (nothing scored yet, or frames too small for SSIM)."""
    return ['unknown' if np.isnan(m) or np.isnan(c) else 'yes' if m > c else 'no'
            for m, c in zip(model_ssim, copy_last_ssim, strict=True)]


@dataclass
class HealthInputs:
    """Everything the diagnostic status is made from, gathered by the node once per diagnostics period."""
    model_id: str
    backend: str  # the backend running, also when backend:=auto chose it
    input_rate: float
    prediction_rate: float
    since_last_image: float  # seconds by the node clock; inf before the first image
    input_timeout: float
    buffered: int
    n_in: int
    received: int
    accepted: int
    dropped: dict[str, int]
    resets: int
    held: int
    skipped: int
    predictions: int
    inference_p50: float
    inference_p99: float
    end_to_end_p50: float
    end_to_end_p99: float
    ssim: list[float] = field(default_factory=list)
    psnr: list[float] = field(default_factory=list)
    copy_last_ssim: list[float] = field(default_factory=list)  # copy-last on the frames `ssim` was scored on
    copy_last_psnr: list[float] = field(default_factory=list)
    backend_error: str = ''
    publish_error: str = ''  # the last failure after inference (filmstrip, self-evaluation, publishing); '' once fixed
    publish_errors: int = 0  # predictions whose publishing failed, since start-up
    dropped_recently: int = 0  # dropped since the previous status
    held_recently: int = 0  # ticks filled by repeating a frame since the previous status
    backend_choice: str = ''  # how the backend was chosen (auto: every candidate's start-up timing)
    fallback: list[bool] | None = None  # per horizon, copy-last published instead of the model; None: fallback off
    lost_in_transport: int | None = 0  # images a publisher sent that never arrived (DDS sample lost); None: not known
    lost_recently: int = 0  # of those, since the previous status


def health(h: HealthInputs) -> tuple[int, str, list[tuple[str, str]]]:
    """(level OK/WARN/ERROR, one-line message, key/value pairs) of one diagnostic status."""
    if h.backend_error:
        level, message = ERROR, f'inference failing: {h.backend_error}'
    elif h.publish_error:
        level, message = ERROR, f'publishing failing: {h.publish_error}'
    elif h.since_last_image > h.input_timeout:
        level = WARN
        message = ('no image received yet' if h.since_last_image == float('inf')
                   else f'no image for {h.since_last_image:.1f} s')
    elif h.dropped_recently:
        level, message = WARN, f'{h.dropped_recently} bad image(s) dropped in the last period'
    elif h.lost_recently:
        level, message = WARN, (f'{h.lost_recently} image(s) lost in transport in the last period (sent, never '
                                'delivered: the network, or a transport queue full)')
    elif h.held_recently:
        level = WARN
        message = (f'{h.held_recently} tick(s) had no new frame and repeated the last one (images lost, or the camera '
                   "is slower than the model's frame rate)")
    elif h.buffered < h.n_in:
        level, message = OK, f'filling the buffer ({h.buffered}/{h.n_in} frames)'
    else:
        level, message = OK, 'predicting'
    ms = 1000.0
    values = [
        ('model_id', h.model_id), ('backend', h.backend), ('backend_choice', h.backend_choice),
        ('input_rate_hz', f'{h.input_rate:.2f}'), ('prediction_rate_hz', f'{h.prediction_rate:.2f}'),
        ('images_received', str(h.received)),
        ('images_lost_in_transport', 'unknown' if h.lost_in_transport is None else str(h.lost_in_transport)),
        ('images_accepted', str(h.accepted)),
        ('images_dropped', str(sum(h.dropped.values()))),
        *[(f'dropped_{kind}', str(n)) for kind, n in sorted(h.dropped.items())],
        ('buffer_resets', str(h.resets)), ('held_ticks', str(h.held)), ('buffered_frames', str(h.buffered)),
        ('predictions', str(h.predictions)), ('skipped_windows', str(h.skipped)),
        ('publish_errors', str(h.publish_errors)),
        ('inference_p50_ms', f'{h.inference_p50 * ms:.2f}'), ('inference_p99_ms', f'{h.inference_p99 * ms:.2f}'),
        ('end_to_end_p50_ms', f'{h.end_to_end_p50 * ms:.2f}'), ('end_to_end_p99_ms', f'{h.end_to_end_p99 * ms:.2f}'),
        *[(f'ssim_h{k + 1}', f'{v:.4f}') for k, v in enumerate(h.ssim)],
        *[(f'psnr_h{k + 1}_db', f'{v:.2f}') for k, v in enumerate(h.psnr)],
        *[(f'copy_last_ssim_h{k + 1}', f'{v:.4f}') for k, v in enumerate(h.copy_last_ssim)],
        *[(f'copy_last_psnr_h{k + 1}_db', f'{v:.2f}') for k, v in enumerate(h.copy_last_psnr)],
    ]
    if h.fallback is not None:
        held = [k + 1 for k, f in enumerate(h.fallback) if f]
        values += [('fallback_horizons', ' '.join(f'h{k}' for k in held) or 'none'),
                   ('horizons_falling_back', f'{len(held)}/{len(h.fallback)}')]
    if h.ssim and h.copy_last_ssim:
        verdicts = beats(h.ssim, h.copy_last_ssim)
        known = [v for v in verdicts if v != 'unknown']
        values += [*[(f'beats_copy_last_h{k + 1}', v) for k, v in enumerate(verdicts)],
                   ('horizons_beating_copy_last', f'{known.count("yes")}/{len(known)}')]
    return level, message, values
