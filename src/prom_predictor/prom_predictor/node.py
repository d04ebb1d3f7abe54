"""prom_predictor node: camera/image_raw → PROM-Net → prom/prediction, prom/prediction_image, /diagnostics.

Thin by design: images and parameters become calls on the plain-Python core (stream, inference, self_eval) and
results become messages (messages). Inference runs on its own thread fed by a single-slot mailbox, so the
subscription keeps receiving while the model runs and the newest window always wins.
"""
from __future__ import annotations

import dataclasses
import threading
import time
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from prom_common.node import run_node
from prom_common.params import bind_parameters
from prom_common.stamps import ns_from_seconds, ns_of, to_time
from rcl_interfaces.msg import SetParametersResult
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSPolicyKind, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Image
from std_msgs.msg import Header

from prom_msgs.msg import Prediction
from prom_predictor.config import PredictorConfig, resolve_model_path
from prom_predictor.errors import ConfigError, PromError
from prom_predictor.filmstrip import filmstrip
from prom_predictor.inference import Backend, load_backend
from prom_predictor.messages import diagnostic_status, image_message, prediction_message
from prom_predictor.model_card import load_card
from prom_predictor.self_eval import HealthInputs, LatencyStats, RateMeter, SelfEvaluator, health
from prom_predictor.stream import (
    BadFrame,
    FrameStream,
    InputCounters,
    LatestWindowMailbox,
    PredictionScheduler,
    Window,
    decode_image,
    to_model_input,
)

WARN_EVERY = 5.0  # seconds between two warnings of the same kind


class PredictorNode(Node):
    def __init__(self) -> None:
        super().__init__('prom_predictor')
        self.params = bind_parameters(self, PredictorConfig, on_change=self._on_params)
        cfg = self.params.config
        self.card = load_card(resolve_model_path(cfg.model))
        if cfg.max_gap < self.card.frame_period:
            raise ConfigError(self._gap_problem(cfg.max_gap))
        self.backend: Backend = load_backend(cfg.backend, self.card, cfg.threads)
        self._pending_backend: Backend | None = None
        self.add_on_set_parameters_callback(self._check_against_model)
        self.stream = FrameStream(self.card.n_in, self.card.frame_period, cfg.max_gap)
        self.period_ns = self.stream.period_ns
        self.counters = InputCounters()
        self.mailbox = LatestWindowMailbox()
        self.scheduler = PredictionScheduler(self.mailbox, cfg.predict_rate)
        self._reset_stats(cfg.stats_window)
        self.input_rate, self.prediction_rate = RateMeter(), RateMeter()
        self.predictions, self.backend_error, self._dropped_before, self._held_before = 0, '', 0, 0
        self.publish_error, self.publish_errors = '', 0
        self._last_image, self._frame_id, self._warned = float('-inf'), '', dict[str, float]()
        reliability = ReliabilityPolicy.BEST_EFFORT if cfg.reliability == 'best_effort' else ReliabilityPolicy.RELIABLE
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=cfg.depth, reliability=reliability)
        # relative names, like camera_replay, mpc_planner and prom_sim, so that a namespace moves the whole chain;
        # /diagnostics stays absolute (ROS convention: one aggregated topic)
        self._qos_warned = False
        self.create_subscription(Image, 'camera/image_raw', self._on_image, qos,
                                 event_callbacks=SubscriptionEventCallbacks(incompatible_qos=self._on_incompatible_qos))
        self.prediction_pub = self.create_publisher(Prediction, 'prom/prediction', 10)
        self.filmstrip_pub = self.create_publisher(Image, 'prom/prediction_image', 10)
        self.diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self._diagnostics_timer = self.create_timer(cfg.diagnostics_period, self._publish_diagnostics)
        self._rate_timer = self._make_rate_timer(cfg.predict_rate)
        self._worker = threading.Thread(target=self._predict_loop, name='inference', daemon=True)
        self._worker.start()
        self.get_logger().info(f'model {self.card.id} ({self.card.n_in}→{self.card.n_out} frames of '
                               f'{self.card.width}×{self.card.height}×{self.card.channels}, every '
                               f'{self.card.frame_period:g} s) on {cfg.backend} with {cfg.threads} thread(s)')

    # --- images in -------------------------------------------------------------------------------------------------
    def _on_image(self, msg: Image) -> None:
        received, now = time.monotonic(), self._now()
        self.counters.received += 1
        self.input_rate.tick(now)
        self._last_image = now
        card, cfg = self.card, self.params.config
        try:
            image = decode_image(msg.encoding, msg.height, msg.width, msg.step, msg.data, bool(msg.is_bigendian),
                                 cfg.float_max)
            result = self.stream.push(ns_of(msg.header.stamp), to_model_input(image, card.channels, card.height,
                                                                                 card.width))
        except BadFrame as e:
            self.counters.dropped[e.kind] += 1
            self._warn(e.kind, f'dropped an image ({e.kind}): {e}')
            return
        except Exception as e:  # noqa: BLE001 - whatever else an odd image trips, the node must not stop on input
            self.counters.dropped['other'] += 1
            self._warn('other', f'dropped an image (other): {type(e).__name__}: {e}')
            return
        self.counters.accepted += 1
        self._frame_id = msg.header.frame_id
        if result.reset:
            self.counters.resets += 1
            self._warn('reset', f'buffer reset: {result.reset}')
        for tick in result.ticks:
            self.counters.held += tick.held
            if cfg.self_evaluation and not tick.held:
                self.evaluator.observe(tick.epoch, tick.index, tick.frame)
        if result.window is not None:
            self.scheduler.offer(dataclasses.replace(result.window, received=received))

    def _on_incompatible_qos(self, info: Any) -> None:
        """A camera publisher that can never be matched: say once what to change (usually `reliability`)."""
        if self._qos_warned:
            return
        self._qos_warned = True
        policy = QoSPolicyKind(info.last_policy_kind).name.lower()
        if policy == 'reliability':
            hint = ("a best-effort publisher cannot feed a reliable subscription: set this node's parameter "
                    'reliability:=best_effort (the REP-2003 default for camera images)')
        else:
            hint = f"make the publisher's {policy} QoS compatible with this subscription's"
        self.get_logger().warning(f'an image publisher on {self.resolve_topic_name("camera/image_raw")} offers '
                                  f'incompatible QoS ({policy}), so none of its images arrive: {hint}')

    # --- inference thread ------------------------------------------------------------------------------------------
    def _predict_loop(self) -> None:
        while (window := self.mailbox.take()) is not None:
            backend, cfg = self.backend, self.params.config
            start = time.monotonic()
            try:
                predicted, latent = backend.predict(window.frames)
                if not (np.isfinite(predicted).all() and np.isfinite(latent).all()):
                    raise ValueError('the model returned NaN or inf')
            except Exception as e:  # noqa: BLE001 - a failing model is reported in diagnostics, the node goes on
                self.backend_error = f'{type(e).__name__}: {e}'
                self._warn('inference', f'prediction failed: {self.backend_error}')
                continue
            self.inference_latency.add(time.monotonic() - start)
            try:
                self._publish(window, predicted, latent, cfg)
                self.publish_error = ''
            except Exception as e:  # noqa: BLE001 - reported in diagnostics; the thread must outlive a bad prediction
                if not self.context.ok():
                    return  # publishing raced the shutdown of the context on Ctrl-C
                self.publish_error, self.publish_errors = f'{type(e).__name__}: {e}', self.publish_errors + 1
                self._warn('publish', f'publishing a prediction failed: {self.publish_error}')

    def _publish(self, window: Window, predicted: np.ndarray, latent: np.ndarray, cfg: PredictorConfig) -> None:
        self.prediction_pub.publish(prediction_message(window, predicted, latent, self.period_ns, self.card.id,
                                                       self._frame_id))
        self.end_to_end_latency.add(time.monotonic() - window.received)
        self.backend_error = ''
        self.predictions += 1
        self.prediction_rate.tick(self._now())
        if cfg.publish_filmstrip:
            strip = filmstrip(window.frames[0], predicted[0])
            self.filmstrip_pub.publish(image_message(strip, window.stamp_ns, self._frame_id))
        if cfg.self_evaluation:
            self.evaluator.add_prediction(window.epoch, window.index, predicted[0])
            self.evaluator.score()

    # --- diagnostics -----------------------------------------------------------------------------------------------
    def _publish_diagnostics(self) -> None:
        now, cfg, c = self._now(), self.params.config, self.counters
        dropped = sum(c.dropped.values())
        ssim, psnr = self.evaluator.means() if cfg.self_evaluation else ([], [])
        inf, e2e = self.inference_latency, self.end_to_end_latency
        level, message, values = health(HealthInputs(
            model_id=self.card.id, backend=cfg.backend, input_rate=self.input_rate.rate(now),
            prediction_rate=self.prediction_rate.rate(now), since_last_image=now - self._last_image,
            input_timeout=cfg.input_timeout, buffered=len(self.stream.ring_buffer), n_in=self.card.n_in,
            received=c.received, accepted=c.accepted, dropped=dict(c.dropped), resets=c.resets, held=c.held,
            skipped=self.mailbox.skipped, predictions=self.predictions,
            inference_p50=inf.percentile(50), inference_p99=inf.percentile(99),
            end_to_end_p50=e2e.percentile(50), end_to_end_p99=e2e.percentile(99), ssim=ssim, psnr=psnr,
            backend_error=self.backend_error, publish_error=self.publish_error, publish_errors=self.publish_errors,
            dropped_recently=dropped - self._dropped_before,
            held_recently=c.held - self._held_before))
        self._dropped_before, self._held_before = dropped, c.held
        status = diagnostic_status(f'{self.get_name()}: prediction', self.card.id, level, message, values)
        header = Header(stamp=to_time(ns_from_seconds(now)))
        self.diagnostics_pub.publish(DiagnosticArray(header=header, status=[status]))

    # --- parameters ------------------------------------------------------------------------------------------------
    def _check_against_model(self, params: list[Any]) -> SetParametersResult:
        """Rules that need the model: max_gap ≥ frame_period; a new backend/threads must load before it is taken."""
        values, cfg = {p.name: p.value for p in params}, self.params.config
        if isinstance(values.get('max_gap'), float) and values['max_gap'] < self.card.frame_period:
            return SetParametersResult(successful=False, reason=self._gap_problem(values['max_gap']))
        if 'backend' in values or 'threads' in values:
            try:
                self._pending_backend = load_backend(str(values.get('backend', cfg.backend)), self.card,
                                                     int(values.get('threads', cfg.threads)))
            except (PromError, TypeError, ValueError) as e:
                return SetParametersResult(successful=False, reason=f'cannot switch the backend: {e}')
        return SetParametersResult(successful=True)

    def _on_params(self, cfg: PredictorConfig, changed: set[str]) -> None:
        if changed & {'backend', 'threads'} and self._pending_backend is not None:
            self.backend, self._pending_backend = self._pending_backend, None
            self.get_logger().info(f'inference now on {cfg.backend} with {cfg.threads} thread(s)')
        self.stream.max_gap = cfg.max_gap
        if 'stats_window' in changed:
            self._reset_stats(cfg.stats_window)
        if 'diagnostics_period' in changed:
            self.destroy_timer(self._diagnostics_timer)
            self._diagnostics_timer = self.create_timer(cfg.diagnostics_period, self._publish_diagnostics)
        if 'predict_rate' in changed:
            if self._rate_timer is not None:
                self.destroy_timer(self._rate_timer)
            self.scheduler.rate = cfg.predict_rate
            self._rate_timer = self._make_rate_timer(cfg.predict_rate)
        self.get_logger().info(f'parameters changed: {", ".join(sorted(changed))}')

    # --- helpers ---------------------------------------------------------------------------------------------------
    def _reset_stats(self, window: int) -> None:
        self.evaluator = SelfEvaluator(self.card.n_out, window)
        self.inference_latency, self.end_to_end_latency = LatencyStats(window), LatencyStats(window)

    def _make_rate_timer(self, rate: float) -> Any:
        return self.create_timer(1.0 / rate, self.scheduler.on_timer) if rate > 0 else None

    def _gap_problem(self, max_gap: float) -> str:
        return (f"parameter 'max_gap': {max_gap:g} s is shorter than the model's frame period "
                f'{self.card.frame_period:g} s, so every frame would reset the buffer; use at least that')

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds / 1e9

    def _warn(self, kind: str, text: str) -> None:
        now = time.monotonic()
        if now - self._warned.get(kind, -WARN_EVERY) >= WARN_EVERY:
            self._warned[kind] = now
            self.get_logger().warning(text)

    def destroy_node(self) -> None:
        self.mailbox.close()
        self._worker.join(timeout=5.0)
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node(PredictorNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
