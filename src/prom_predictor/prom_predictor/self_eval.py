"""Online self-evaluation and health figures of the running predictor, in plain Python (no rclpy).

`SelfEvaluator` keeps each recent prediction until the real frames it was about arrive on the model's frame grid,
then scores it per horizon (SSIM, PSNR from prom_predictor.metrics) and keeps running means over the last `window`
scores. `LatencyStats` and `RateMeter` give latency percentiles and event rates; `health` turns all of it into the
level, message and key/value pairs of one diagnostic status.
"""
from __future__ import annotations

import threading
from collections import deque
from dataclasses import dataclass, field

import numpy as np
from prom_common.diagnostics import ERROR, OK, WARN, RateMeter  # noqa: F401 - RateMeter: the node's import

from prom_predictor.metrics import psnr, ssim

PSNR_CAP = 99.0  # dB: a perfect prediction has infinite PSNR; capped so that running means stay finite


class SelfEvaluator:
    """Per-horizon SSIM/PSNR of predictions against the frames that later fill the ticks they predicted.

    `observe` only queues the frame (the subscription calls it and must stay fast); `score` does the work, on the
    inference thread right after a prediction is published, so scoring never delays a prediction."""

    def __init__(self, n_out: int, window: int) -> None:
        self.n_out = n_out
        self._pending: dict[tuple[int, int], np.ndarray] = {}  # (epoch, base tick) -> predicted (n_out, C, H, W)
        self._observed: deque[tuple[int, int, np.ndarray]] = deque(maxlen=4 * n_out)  # frames not yet scored
        self._ssim: list[deque[float]] = [deque(maxlen=window) for _ in range(n_out)]
        self._psnr: list[deque[float]] = [deque(maxlen=window) for _ in range(n_out)]
        self._lock = threading.Lock()
        self.scored = 0

    def add_prediction(self, epoch: int, base_index: int, predicted: np.ndarray) -> None:
        with self._lock:
            self._pending[(epoch, base_index)] = predicted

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
                        matched.append((horizon, self._pending[(e, base)][horizon - 1]))
                        if horizon == self.n_out:
                            del self._pending[(e, base)]
            if matched:
                self._score(matched, frame)

    def _score(self, matched: list[tuple[int, np.ndarray]], frame: np.ndarray) -> None:
        predicted = np.stack([p for _, p in matched])  # (M, C, H, W)
        target = np.broadcast_to(frame, predicted.shape)
        psnrs = np.minimum(psnr(predicted, target), PSNR_CAP).mean(axis=1)  # mean over channels
        ssims = ssim(predicted, target).mean(axis=1) if min(frame.shape[-2:]) >= 11 else np.full(len(matched), np.nan)
        with self._lock:
            for (horizon, _), s, p in zip(matched, ssims, psnrs, strict=True):
                self._ssim[horizon - 1].append(float(s))
                self._psnr[horizon - 1].append(float(p))
                self.scored += 1

    def means(self) -> tuple[list[float], list[float]]:
        """Running mean SSIM and PSNR per horizon 1..n_out (NaN where nothing was scored yet)."""
        with self._lock:
            return ([float(np.mean(d)) if d else float('nan') for d in self._ssim],
                    [float(np.mean(d)) if d else float('nan') for d in self._psnr])


class LatencyStats:
    """Percentiles of the last `window` durations (seconds)."""

    def __init__(self, window: int) -> None:
        self._values: deque[float] = deque(maxlen=window)
        self._lock = threading.Lock()

    def add(self, seconds: float) -> None:
        with self._lock:
            self._values.append(seconds)

    def percentile(self, q: float) -> float:
        with self._lock:
            return float(np.percentile(self._values, q)) if self._values else float('nan')

    def __len__(self) -> int:
        return len(self._values)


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
    backend_error: str = ''
    publish_error: str = ''  # the last failure after inference (filmstrip, self-evaluation, publishing); '' once fixed
    publish_errors: int = 0  # predictions whose publishing failed, since start-up
    dropped_recently: int = 0  # dropped since the previous status
    held_recently: int = 0  # ticks filled by repeating a frame since the previous status
    backend_choice: str = ''  # how the backend was chosen (auto: every candidate's start-up timing)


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
        ('images_received', str(h.received)), ('images_accepted', str(h.accepted)),
        ('images_dropped', str(sum(h.dropped.values()))),
        *[(f'dropped_{kind}', str(n)) for kind, n in sorted(h.dropped.items())],
        ('buffer_resets', str(h.resets)), ('held_ticks', str(h.held)), ('buffered_frames', str(h.buffered)),
        ('predictions', str(h.predictions)), ('skipped_windows', str(h.skipped)),
        ('publish_errors', str(h.publish_errors)),
        ('inference_p50_ms', f'{h.inference_p50 * ms:.2f}'), ('inference_p99_ms', f'{h.inference_p99 * ms:.2f}'),
        ('end_to_end_p50_ms', f'{h.end_to_end_p50 * ms:.2f}'), ('end_to_end_p99_ms', f'{h.end_to_end_p99 * ms:.2f}'),
        *[(f'ssim_h{k + 1}', f'{v:.4f}') for k, v in enumerate(h.ssim)],
        *[(f'psnr_h{k + 1}_db', f'{v:.2f}') for k, v in enumerate(h.psnr)],
    ]
    return level, message, values
