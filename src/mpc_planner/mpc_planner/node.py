"""mpc_planner node: predictions, odometry, camera_info and a goal in; cmd_vel and the chosen rollout (mpc/plan) out.

Everything that decides anything lives in `MpcPlanner`; this file only turns messages into its calls and its plans
back into messages.
"""
from __future__ import annotations

import math
import time
from collections import Counter

from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped, Twist, TwistStamped
from nav_msgs.msg import Odometry, Path
from prom_common.diagnostics import OK, WARN, Diagnostics, LatencyStats, RateMeter, Report
from prom_common.errors import PromError
from prom_common.image_encoding import grey_image
from prom_common.node import run_node
from prom_common.params import bind_parameters
from prom_common.stamps import seconds
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Header

from mpc_planner.config import PlannerConfig
from mpc_planner.data import CameraFrame, Plan
from mpc_planner.errors import PredictionRejected
from mpc_planner.planner import MpcPlanner
from prom_msgs.msg import Prediction, VelocityPlan

THROTTLE_S = 5.0
STATUS_LINES = {
    'stale': 'no prediction newer than prediction_timeout: publishing zero velocity',
    'no_camera_info': 'waiting for camera_info: publishing zero velocity',
    'warming_up': 'background estimate warming up: publishing zero velocity',
    'goal_reached': 'goal reached: stopped',
    'non_finite': 'the plan came out NaN/inf: publishing zero velocity',
    'ok': 'planning',
}


class MpcPlannerNode(Node):
    def __init__(self) -> None:
        super().__init__('mpc_planner')
        self.params = bind_parameters(self, PlannerConfig, on_change=self._on_params)
        config = self.params.config
        self.planner = MpcPlanner(config)
        self.status = ''
        self.restarts = 0                           # planner restarts already logged
        self.last_warning: dict[str, float] = {}   # per kind of rejection: steady time of its last warning
        self.before_clock = 0   # predictions that came before the simulated clock started (use_sim_time)
        self.pose_source = ''
        self.accepted_stamp = Time()                # header.stamp of the newest accepted prediction
        self.cmd_publisher = self.create_publisher(TwistStamped if config.enable_stamped_cmd_vel else Twist,
                                                   'cmd_vel', 10)
        self.plan_publisher = self.create_publisher(Path, 'mpc/plan', 10)
        self.velocity_plan_publisher = self.create_publisher(VelocityPlan, 'mpc/velocity_plan', 10)
        # Subscribers take the sensor-data QoS (REP-2003): best effort matches both reliable and best-effort
        # publishers, and only the newest prediction matters.
        self.create_subscription(Prediction, 'prom/prediction', self._on_prediction, qos_profile_sensor_data)
        self.create_subscription(CameraInfo, 'camera/camera_info', self._on_camera_info, qos_profile_sensor_data)
        self.create_subscription(Odometry, 'odom', self._on_odometry, qos_profile_sensor_data)
        self.create_subscription(PoseStamped, 'goal_pose', self._on_goal, 10)
        if config.obstacle_predictor in ('constant_velocity', 'reactive'):
            self.create_subscription(Image, 'camera/image_raw', self._on_image, qos_profile_sensor_data)
        self.control_timer = self.create_timer(1.0 / config.control_rate, self._cycle)
        self.rejected_input = Counter[str]()       # camera_info, camera images and goals the node refused
        self.control_rate, self.command = RateMeter(), (0.0, 0.0)
        # compute time of the last 200: a prediction turned into the cost map, one MPPI cycle
        self.prediction_time, self.cycle_time = LatencyStats(200), LatencyStats(200)
        self.diagnostics = Diagnostics(self, 'planning', config.obstacle_predictor, self._report)
        critics = ', '.join(self.planner.critics) or 'none'
        self.get_logger().info(f'planning with {config.obstacle_predictor} obstacles, {config.samples} samples, '
                               f'critics {critics}; goal ({config.goal_x}, {config.goal_y})')

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _on_params(self, config: PlannerConfig, changed: set[str]) -> None:
        self.planner.reconfigure(config)
        if changed & {'goal_x', 'goal_y'}:
            self.planner.set_goal(config.goal_x, config.goal_y)

    def _on_prediction(self, msg: Prediction) -> None:
        if self._now() == 0.0:   # use_sim_time before the first /clock: no time to place it in yet, not a fault
            self.before_clock += 1
            return
        accepted = self.planner.accepted
        start = time.perf_counter()
        try:
            self.planner.on_prediction_message(msg, self._now())
            self.prediction_time.add(time.perf_counter() - start)
        except PredictionRejected as e:
            # throttled per kind, so a second kind of fault is not hidden behind the first
            now = time.monotonic()
            if now - self.last_warning.get(e.kind, -math.inf) >= THROTTLE_S:
                self.last_warning[e.kind] = now
                self.get_logger().warning(f'rejected prediction ({e.kind}, {self.planner.rejected[e.kind]} so far; '
                                          f'treated as no prediction): {e}')
            return
        self._say_restart()
        if self.planner.accepted != accepted:
            self.accepted_stamp = msg.header.stamp   # exact, for mpc/velocity_plan (the core keeps float seconds)
            if self.params.config.plan_on_prediction:
                self.control_timer.reset()   # the timer's next cycle a control period after this one
                self._cycle()

    def _on_camera_info(self, msg: CameraInfo) -> None:
        camera = self.planner.camera
        if camera is not None and (camera.width, camera.height) == (msg.width, msg.height) \
                and list(camera.K) == list(msg.k):
            return
        try:
            self.planner.set_camera(list(msg.k), msg.width, msg.height)
        except PromError as e:   # MpcError, or the CameraModelError of unusable intrinsics
            self.rejected_input['camera_info'] += 1
            self.get_logger().warning(str(e), throttle_duration_sec=THROTTLE_S)

    def _on_image(self, msg: Image) -> None:
        try:
            self.planner.observe(CameraFrame(seconds(msg.header.stamp), grey_image(msg)))
        except ValueError as e:
            self.rejected_input['image'] += 1
            self.get_logger().warning(f'camera image dropped: {e}', throttle_duration_sec=THROTTLE_S)

    def _on_odometry(self, msg: Odometry) -> None:
        q = msg.pose.pose.orientation
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
        p = msg.pose.pose.position
        try:
            self.planner.on_odometry(seconds(msg.header.stamp), (p.x, p.y, yaw), msg.twist.twist.linear.x,
                                     msg.twist.twist.angular.z)
        except ValueError as e:
            self.planner.rejected['odometry'] = self.planner.rejected.get('odometry', 0) + 1
            self.get_logger().warning(f'odometry dropped: {e}', throttle_duration_sec=THROTTLE_S)

    def _on_goal(self, msg: PoseStamped) -> None:
        config = self.params.config
        x, y, frame = msg.pose.position.x, msg.pose.position.y, msg.header.frame_id
        if frame not in ('', config.robot_frame, config.odom_frame):
            self.rejected_input['goal'] += 1
            self.get_logger().warning(f"goal in frame '{frame}' ignored: send it in '{config.robot_frame}' or "
                                      f"'{config.odom_frame}' (the planner has no tf)",
                                      throttle_duration_sec=THROTTLE_S)
            return
        try:
            new = (self.planner.set_goal(x, y) if frame in ('', config.robot_frame)
                   else self.planner.set_goal_in_odometry_frame(x, y))
        except ValueError as e:   # NaN/inf, or farther than any goal of a robot
            self.rejected_input['goal'] += 1
            self.get_logger().warning(f'goal ignored: {e}', throttle_duration_sec=THROTTLE_S)
            return
        if new:   # the same goal sent again (each cycle, by some senders) is said once
            waiting = ' (kept until odometry arrives)' if self.planner.pending_odom_goal is not None else ''
            self.get_logger().info(f"new goal ({x:.2f}, {y:.2f}) in '{frame or config.robot_frame}'{waiting}")

    def _cycle(self) -> None:
        now = self._now()
        start = time.perf_counter()
        plan = self.planner.step(now)
        self.cycle_time.add(time.perf_counter() - start)
        self._say_restart()
        v, w = plan.command
        twist = Twist()
        twist.linear.x, twist.angular.z = v, w
        # one stamp for the cycle's cmd_vel, mpc/plan and mpc/velocity_plan: a command is found in the plans by it
        header = Header(stamp=self.get_clock().now().to_msg(), frame_id=self.params.config.robot_frame)
        stamped = self.params.config.enable_stamped_cmd_vel   # as Nav2's enable_stamped_cmd_vel
        self.cmd_publisher.publish(TwistStamped(header=header, twist=twist) if stamped else twist)
        self.control_rate.tick(time.monotonic())
        self.command = (v, w)
        source = self.planner.pose_source(now)
        if source != self.pose_source:
            self.get_logger().info('pose from odometry' if source == 'odometry' else
                                   'no fresh odometry: dead-reckoning the commands')
            self.pose_source = source
        self.plan_publisher.publish(self._path(plan, header))
        self.velocity_plan_publisher.publish(self._velocity_plan(plan, header))
        if plan.status != self.status:   # say each change of state once, not every cycle
            rejected = sum(self.planner.rejected.values())
            line = (f'{STATUS_LINES.get(plan.status, plan.status)} (predictions accepted {self.planner.accepted}, '
                    f'rejected {rejected})')
            if plan.status in ('ok', 'goal_reached'):
                self.get_logger().info(line)
            else:
                self.get_logger().warning(line)
            self.status = plan.status

    def _report(self) -> Report:
        """/diagnostics: every field in this one dict, so that adding one is one line."""
        planner = self.planner
        fields = {
            'status': self.status or 'starting',
            'control_rate_hz': self.control_rate.rate(time.monotonic()),
            'linear_x': self.command[0], 'angular_z': self.command[1],
            'predictions_accepted': planner.accepted,
            'predictions_conditioned_on_motion': planner.conditioned,   # frames from the planned poses: compensated
            'predictions_rejected': sum(n for kind, n in planner.rejected.items() if kind != 'odometry'),
            'predictions_before_clock': self.before_clock,
            **{f'rejected_{kind}': n for kind, n in sorted(planner.rejected.items())},
            'restarts': planner.restarts,
            **{f'{name}_{q}_ms': f'{stats.percentile(int(q[1:])) * 1e3:.2f}'
               for name, stats in (('prediction', self.prediction_time), ('cycle', self.cycle_time))
               for q in ('p50', 'p99')},
            'pose_source': self.pose_source or 'none yet',
            **{f'{kind}_rejected': self.rejected_input[kind] for kind in ('camera_info', 'image', 'goal')},
            'parameters_rejected': self.params.rejected,
        }
        level = OK if self.status in ('ok', 'goal_reached') else WARN
        return Report(level, STATUS_LINES.get(self.status, self.status or 'starting'), fields)

    def _say_restart(self) -> None:
        if self.planner.restarts != self.restarts:
            self.restarts = self.planner.restarts
            self.get_logger().warning(f'{self.planner.restart_reason}: taking it as a new stream (watchdog, warm '
                                      'start and dead-reckoning times reset; goal kept)')

    def _path(self, plan: Plan, header: Header) -> Path:
        path = Path(header=header)
        for x, y, yaw in [(0.0, 0.0, 0.0), *plan.poses.tolist()]:
            pose = PoseStamped()
            pose.header = path.header
            pose.pose.position.x, pose.pose.position.y = float(x), float(y)
            pose.pose.orientation.z, pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            path.poses.append(pose)
        return path

    def _velocity_plan(self, plan: Plan, header: Header) -> VelocityPlan:
        msg = VelocityPlan(header=header, step=Duration(seconds=plan.model_dt).to_msg())
        if plan.prediction_stamp is not None:   # planned on the newest accepted prediction
            msg.prediction_stamp = self.accepted_stamp
        msg.linear_x = [float(v) for v in plan.controls[:, 0]]
        msg.angular_z = [float(w) for w in plan.controls[:, 1]]
        return msg


def main(args: list[str] | None = None) -> int:
    return run_node(MpcPlannerNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
