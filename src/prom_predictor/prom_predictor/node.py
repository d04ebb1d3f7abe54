"""prom_predictor node: camera/image_raw (raw, or /compressed) → PROM-Net → prom/prediction, prom/prediction_image,
/diagnostics.
A model conditioned on the robot's motion also reads odom and mpc/velocity_plan, an ego-warp model camera/camera_info.

Wiring only: images and parameters become calls on the plain-Python core (`predictor.OnlinePredictor`), its results
become messages. Inference runs on its own thread fed by a single-slot mailbox, so the subscription keeps receiving
while the model runs and the newest window always wins. The constructor declares everything first (parameters,
topics, timers); loading the model and starting the thread come last.
"""
from __future__ import annotations

import threading
import time
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from prom_common.node import run_node
from prom_common.params import bind_parameters
from prom_common.stamps import ns_from_seconds, ns_of, seconds, to_time
from rcl_interfaces.msg import SetParametersResult
from rclpy.event_handler import SubscriptionEventCallbacks, UnsupportedEventTypeError
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSPolicyKind, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, CompressedImage, Image
from std_msgs.msg import Header

from prom_msgs.msg import Prediction, VelocityPlan
from prom_predictor.conditioning import Conditions
from prom_predictor.config import PredictorConfig, open_card
from prom_predictor.errors import PromError
from prom_predictor.filmstrip import filmstrip
from prom_predictor.inference import MODEL_FREE, Backend, open_backend
from prom_predictor.messages import diagnostic_status, image_message, prediction_message
from prom_predictor.predictor import OnlinePredictor, Problem, gap_problem, switch_problem
from prom_predictor.stream import Window

WARN_EVERY = 5.0  # seconds between two warnings of the same kind
# Self-evaluation and onnxruntime_ahead's first part of the next window start this many frame periods after a
# prediction went out, so that its subscribers (mpc_planner plans on it at once) have the CPU first, and ~60 ms are
# left before the next frame (measured in the stack: docs/prom_predictor.md, "End to end").
AHEAD_DELAY = 0.3


class PredictorNode(Node):
    def __init__(self) -> None:
        super().__init__('prom_predictor')
        self.params = bind_parameters(self, PredictorConfig, on_change=self._on_params)
        self.add_on_set_parameters_callback(self._check_against_model)
        cfg = self.params.config
        self._pending_backend: tuple[Backend, str] | None = None
        self._warned: dict[str, float] = {}
        self._qos_warned = False
        reliability = ReliabilityPolicy.BEST_EFFORT if cfg.reliability == 'best_effort' else ReliabilityPolicy.RELIABLE
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=cfg.depth, reliability=reliability)
        # relative names, like camera_replay, mpc_planner and prom_sim, so that a namespace moves the whole chain;
        # /diagnostics stays absolute (ROS convention: one aggregated topic)
        compressed = cfg.image_transport == 'compressed'   # image_transport's name for it: <topic>/compressed
        self.image_topic = 'camera/image_raw/compressed' if compressed else 'camera/image_raw'
        events = {'incompatible_qos': self._on_incompatible_qos, 'message_lost': self._on_lost}
        try:
            self._subscribe_images(compressed, qos, events)
        except UnsupportedEventTypeError:   # an RMW that does not report lost messages: the count is 'unknown'
            del events['message_lost']
            self._subscribe_images(compressed, qos, events)
        lost_reported = 'message_lost' in events
        self.prediction_pub = self.create_publisher(Prediction, 'prom/prediction', 10)
        self.filmstrip_pub = self.create_publisher(Image, 'prom/prediction_image', 10)
        self.diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self._diagnostics_timer = self.create_timer(cfg.diagnostics_period, self._publish_diagnostics)
        self._rate_timer: Any = None
        # heavy work last: the model, then the inference thread
        self.card = open_card(cfg)
        if cfg.backend in MODEL_FREE and cfg.model:
            self.get_logger().warning(f'backend {cfg.backend} needs no model: model:={cfg.model} is not used')
        backend, choice = open_backend(cfg.backend, self.card, cfg.threads)
        self._log_choice(choice)
        self.core = OnlinePredictor(cfg, self.card, backend, choice)
        if not lost_reported:
            self.core.counters.lost_in_transport = None
        self.period_ns = self.core.stream.period_ns
        conditioning = self.core.conditioning
        if conditioning.needs_motion:   # sensor-data QoS (REP-2003), as mpc_planner subscribes to odom
            self.create_subscription(Odometry, 'odom', self._on_odometry, qos_profile_sensor_data)
            self.create_subscription(VelocityPlan, 'mpc/velocity_plan', self._on_plan, qos_profile_sensor_data)
        if conditioning.needs_camera:   # beside the image topic, as mpc_planner reads it
            self.create_subscription(CameraInfo, 'camera/camera_info', self._on_camera_info, qos_profile_sensor_data)
        self._rate_timer = self._make_rate_timer(cfg.predict_rate)
        self._worker: threading.Thread | None = threading.Thread(target=self._predict_loop, name='inference',
                                                                 daemon=True)
        self._worker.start()
        what = 'no model' if cfg.backend in MODEL_FREE else f'model {self.card.id}'
        given = f', conditioned on {", ".join(self.card.input_names[1:])}' if self.card.conditioning else ''
        self.get_logger().info(f'{what} ({self.card.n_in}→{self.card.n_out} frames of '
                               f'{self.card.width}×{self.card.height}×{self.card.channels}, every '
                               f'{self.card.frame_period:g} s{given}) on {backend.name} with {cfg.threads} thread(s)')

    # --- images in -------------------------------------------------------------------------------------------------
    def _subscribe_images(self, compressed: bool, qos: QoSProfile, events: dict[str, Any]) -> None:
        self.create_subscription(CompressedImage if compressed else Image, self.image_topic,
                                 self._on_compressed if compressed else self._on_image, qos,
                                 event_callbacks=SubscriptionEventCallbacks(**events))

    def _on_image(self, msg: Image) -> None:
        self._warn(self.core.on_image(msg.encoding, msg.height, msg.width, msg.step, msg.data, bool(msg.is_bigendian),
                                      ns_of(msg.header.stamp), msg.header.frame_id, self._now()))

    def _on_compressed(self, msg: CompressedImage) -> None:
        self._warn(self.core.on_compressed(msg.format, msg.data, ns_of(msg.header.stamp), msg.header.frame_id,
                                           self._now()))

    # --- what a conditioned model is given ---------------------------------------------------------------------------
    def _on_odometry(self, msg: Odometry) -> None:
        twist = msg.twist.twist
        self._warn_if('odometry', self.core.conditioning.on_odometry(ns_of(msg.header.stamp), twist.linear.x,
                                                                       twist.angular.z))

    def _on_plan(self, msg: VelocityPlan) -> None:
        self._warn_if('plan', self.core.conditioning.on_plan(ns_of(msg.header.stamp), seconds(msg.step),
                                                               msg.linear_x, msg.angular_z))

    def _on_camera_info(self, msg: CameraInfo) -> None:
        self._warn_if('camera_info', self.core.conditioning.on_camera_info(list(msg.k), msg.width, msg.height))

    def _on_lost(self, info: Any) -> None:
        """Images a publisher sent that DDS never delivered (a gap in its sequence numbers: the network, a full
        transport queue); counted in /diagnostics beside those received."""
        self.core.counters.lost_in_transport = info.total_count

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
        self.get_logger().warning(f'an image publisher on {self.resolve_topic_name(self.image_topic)} offers '
                                  f'incompatible QoS ({policy}), so none of its images arrive: {hint}')

    # --- inference thread ------------------------------------------------------------------------------------------
    def _predict_loop(self) -> None:
        mailbox = self.core.mailbox
        window = mailbox.take()
        while window is not None:
            result = self.core.infer(window)
            if isinstance(result, Problem):
                self._warn(result)
                window = mailbox.take()
                continue
            try:
                self._publish(window, *result)
                error: Exception | None = None
            except Exception as e:  # noqa: BLE001 - reported in diagnostics; the thread must outlive a bad prediction
                if not self.context.ok():
                    return  # publishing raced the shutdown of the context on Ctrl-C
                error = e
            self._warn(self.core.publish_failed(error))
            # The work no prediction waits for waits a while, so that the planner has the CPU for this one first; a
            # window that comes first (a CPU too loaded to wait) is predicted right after the scoring, nothing ahead
            following = mailbox.take(AHEAD_DELAY * self.period_ns * 1e-9)
            if following is None and mailbox.closed:
                return
            self._warn(self.core.self_evaluate())
            if following is None:
                self._warn(self.core.encode_ahead(window, conditions=result[2]))
                following = mailbox.take()
            window = following

    def _publish(self, window: Window, predicted: np.ndarray, latent: np.ndarray, conditions: Conditions) -> None:
        frame_id = self.core.frame_id
        out, held_last = self.core.fallback(window, predicted, conditions)
        self.prediction_pub.publish(prediction_message(window, out, latent, self.period_ns, self.card.id,
                                                       frame_id, conditions, held_last))
        self.core.published(window, predicted, self._now())
        if self.core.config.publish_filmstrip:
            strip = filmstrip(window.frames[0], out[0])
            self.filmstrip_pub.publish(image_message(strip, window.stamp_ns, frame_id))

    # --- diagnostics -----------------------------------------------------------------------------------------------
    def _publish_diagnostics(self) -> None:
        now = self._now()
        level, message, values = self.core.health(now)
        values = [*values, ('parameters_rejected', str(self.params.rejected))]
        status = diagnostic_status(f'{self.get_name()}: prediction', self.card.id, level, message, values)
        header = Header(stamp=to_time(ns_from_seconds(now)))
        self.diagnostics_pub.publish(DiagnosticArray(header=header, status=[status]))

    # --- parameters ------------------------------------------------------------------------------------------------
    def _check_against_model(self, params: list[Any]) -> SetParametersResult:
        """Rules that need the model: max_gap ≥ frame_period; a new backend/threads must load before it is taken."""
        values, cfg = {p.name: p.value for p in params}, self.params.config
        card = self.card
        if isinstance(values.get('max_gap'), float) and values['max_gap'] < card.frame_period:
            return self._refuse(gap_problem(values['max_gap'], card))
        if 'backend' in values or 'threads' in values:
            if why := switch_problem(cfg.backend, str(values.get('backend', cfg.backend))):
                return self._refuse(why)
            try:
                self._pending_backend = open_backend(str(values.get('backend', cfg.backend)), card,
                                                     int(values.get('threads', cfg.threads)))
            except (PromError, TypeError, ValueError) as e:
                return self._refuse(f'cannot switch the backend: {e}')
        return SetParametersResult(successful=True)

    def _refuse(self, reason: str) -> SetParametersResult:
        self.params.refused()   # counted in diagnostics with the refusals of prom_common.params
        return SetParametersResult(successful=False, reason=reason)

    def _on_params(self, cfg: PredictorConfig, changed: set[str]) -> None:
        backend, choice = None, ''
        if changed & {'backend', 'threads'} and self._pending_backend is not None:
            (backend, choice), self._pending_backend = self._pending_backend, None
            self._log_choice(choice)
            self.get_logger().info(f'inference now on {backend.name} with {cfg.threads} thread(s)')
        self.core.reconfigure(cfg, changed, backend, choice)
        if 'diagnostics_period' in changed:
            self.destroy_timer(self._diagnostics_timer)
            self._diagnostics_timer = self.create_timer(cfg.diagnostics_period, self._publish_diagnostics)
        if 'predict_rate' in changed:
            if self._rate_timer is not None:
                self.destroy_timer(self._rate_timer)
            self._rate_timer = self._make_rate_timer(cfg.predict_rate)
        self.get_logger().info(f'parameters changed: {", ".join(sorted(changed))}')

    # --- helpers ---------------------------------------------------------------------------------------------------
    def _make_rate_timer(self, rate: float) -> Any:
        return self.create_timer(1.0 / rate, self.core.scheduler.on_timer) if rate > 0 else None

    def _log_choice(self, choice: str) -> None:
        if choice.startswith('auto'):
            self.get_logger().info(f'backend {choice}')
        elif choice:
            self.get_logger().warning(f'backend {choice}')

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds / 1e9

    def _warn_if(self, kind: str, text: str) -> None:
        self._warn(Problem(kind, text) if text else None)

    def _warn(self, problem: Problem | None) -> None:
        if problem is None:
            return
        now = time.monotonic()
        if now - self._warned.get(problem.kind, -WARN_EVERY) >= WARN_EVERY:
            self._warned[problem.kind] = now
            self.get_logger().warning(problem.text)

    def destroy_node(self) -> None:
        self.core.mailbox.close()
        if self._worker is not None:
            self._worker.join(timeout=5.0)
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node(PredictorNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
