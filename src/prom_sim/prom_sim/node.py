"""prom_sim node: hosts the closed-loop environment (`SimEnv`) as a robot would appear to the stack.

Publishes the ego camera on camera/image_raw (rgb8) + camera/camera_info, simulated time on /clock, the ego's wheel
odometry (noisy, drifting) on odom and its true pose on prom_sim/ground_truth (nav_msgs/Odometry), ground truth on
prom_sim/crossers (geometry_msgs/PoseArray), prom_sim/goal (PoseStamped) and one JSON
line per finished episode on prom_sim/episode (std_msgs/String); subscribes cmd_vel (geometry_msgs/Twist). The world
advances one step per timer tick, holding the latest command; a stale command (cmd_timeout) means stop.
"""
from __future__ import annotations

import json
import math
import time
from collections import Counter

import numpy as np
from geometry_msgs.msg import Pose, PoseArray, PoseStamped, Twist
from nav_msgs.msg import Odometry
from prom_common.diagnostics import OK, WARN, Diagnostics, RateMeter, Report
from prom_common.errors import ConfigError
from prom_common.node import run_node
from prom_common.params import bind_parameters
from prom_common.stamps import ns_from_seconds, to_time
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String

from .config import SimNodeConfig
from .env import SimEnv, SimEnvConfig
from .scenarios import family


def _pose(x: float, y: float, yaw: float) -> Pose:
    p = Pose()
    p.position.x, p.position.y = float(x), float(y)
    p.orientation.z, p.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return p


class SimNode(Node):
    def __init__(self) -> None:
        super().__init__('prom_sim')
        self.params = bind_parameters(self, SimNodeConfig)
        cfg = self.params.config
        self.family = family(cfg.family) if cfg.family else None
        self.hold_until = 0.0   # simulated time (this episode's) until which the family holds the ego still
        self.episode = 0
        self.sim_offset = 0.0  # simulated time of earlier episodes, so stamps and /clock never go back
        self.command = (0.0, 0.0)
        self.command_time = -math.inf
        self.image_pub = self.create_publisher(Image, 'camera/image_raw', 10)
        self.info_pub = self.create_publisher(CameraInfo, 'camera/camera_info', 10)
        self.clock_pub = self.create_publisher(Clock, '/clock', 10)
        self.odom_pub = self.create_publisher(Odometry, 'odom', 10)
        self.truth_pub = self.create_publisher(Odometry, 'prom_sim/ground_truth', 10)
        self.crossers_pub = self.create_publisher(PoseArray, 'prom_sim/crossers', 10)
        self.future_pub = self.create_publisher(PoseArray, 'prom_sim/crossers_future', 10)
        self.goal_pub = self.create_publisher(PoseStamped, 'prom_sim/goal', 10)
        self.episode_pub = self.create_publisher(String, 'prom_sim/episode', 10)
        self.create_subscription(Twist, 'cmd_vel', self._on_cmd_vel, qos_profile_sensor_data)
        # heavy work last: the MuJoCo world and its renderer
        try:
            self.env = SimEnv(SimEnvConfig(environment=cfg.environment, width=cfg.width, height=cfg.height,
                                           control_period=1.0 / cfg.step_rate, max_steps=cfg.max_steps,
                                           crossers=self.family.crossers if self.family else cfg.crossers,
                                           goal_distance=cfg.goal_distance, odometry=cfg.odometry_noise()))
        except Exception as e:  # noqa: BLE001 - MuJoCo/GL start-up failures become one clear line
            raise ConfigError(f'cannot start the simulator: {e}') from None
        self.camera_info = self._camera_info()
        obs, info = self._reset(cfg.seed)
        self._publish(obs, info)
        self.create_timer(1.0 / (cfg.step_rate * cfg.real_time_factor), self._on_timer)
        self.cmd_received, self.cmd_rejected, self._rejected_reported = 0, 0, 0
        self.outcomes, self.step_rate = Counter[str](), RateMeter()
        self.diagnostics = Diagnostics(self, 'simulation', cfg.environment, self._report)
        scenarios = f"family '{cfg.family}'" if self.family else f'{cfg.crossers} crossing robot(s)'
        self.get_logger().info(f'{cfg.environment}: {scenarios}, {cfg.width}x{cfg.height} '
                               f'camera at {cfg.step_rate:g} Hz sim, real-time factor {cfg.real_time_factor:g}')

    def _now(self) -> float:
        return self.sim_offset + self.env.scene.time

    def _on_cmd_vel(self, msg: Twist) -> None:
        v, w = float(msg.linear.x), float(msg.angular.z)
        self.cmd_received += 1
        if not (math.isfinite(v) and math.isfinite(w)):
            self.cmd_rejected += 1
            self.get_logger().warning('cmd_vel with NaN/inf dropped', throttle_duration_sec=5.0)
            return
        self.command = (v, w)
        self.command_time = self._now()

    def _on_timer(self) -> None:
        cfg = self.params.config
        fresh = self._now() - self.command_time <= cfg.cmd_timeout
        held = self.env.scene.time < self.hold_until - 1e-9
        action = np.array(self.command if fresh and not held else (0.0, 0.0))
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.step_rate.tick(time.monotonic())
        self._publish(obs, info)
        if terminated or truncated:
            outcome = 'collision' if info['collision'] else 'goal' if info.get('reached_goal') else 'timeout'
            result = {'episode': self.episode, 'seed': cfg.seed + self.episode, 'outcome': outcome,
                      'time': round(info['time'], 3), 'distance_to_goal': round(info['distance_to_goal'], 3)}
            self.episode_pub.publish(String(data=json.dumps(result)))
            self.outcomes[outcome] += 1
            self.get_logger().info(f'episode {self.episode} ended: {outcome} after {info["time"]:.1f} s')
            if cfg.auto_reset:
                self.sim_offset += self.env.scene.time
                self.episode += 1
                obs, info = self._reset(cfg.seed + self.episode)
                self._publish(obs, info)

    def _reset(self, seed: int) -> tuple[np.ndarray, dict]:
        scenario = self.family.make(seed) if self.family else None
        self.hold_until = scenario.hold_s if scenario else 0.0
        return self.env.reset(seed=seed, options=scenario.options if scenario else None)

    def _publish(self, obs: np.ndarray, info: dict) -> None:
        cfg = self.params.config
        stamp = to_time(ns_from_seconds(self._now()))
        if cfg.publish_clock:
            self.clock_pub.publish(Clock(clock=stamp))
        image = Image(height=obs.shape[0], width=obs.shape[1], encoding='rgb8', is_bigendian=0,
                      step=obs.shape[1] * 3, data=obs.tobytes())
        image.header.stamp, image.header.frame_id = stamp, cfg.frame_id
        self.camera_info.header.stamp = stamp
        self.image_pub.publish(image)
        self.info_pub.publish(self.camera_info)
        for publisher, (x, y, yaw, v, w) in ((self.odom_pub, info['odometry']),
                                             (self.truth_pub, (*info['ego_pose'], *info['ego_velocity']))):
            odom = Odometry()
            odom.header.stamp, odom.header.frame_id, odom.child_frame_id = stamp, cfg.world_frame, 'base_link'
            odom.pose.pose = _pose(x, y, yaw)
            odom.twist.twist.linear.x, odom.twist.twist.angular.z = float(v), float(w)
            publisher.publish(odom)
        crossers = PoseArray(poses=[_pose(*p) for p in info['crosser_poses']])
        crossers.header.stamp, crossers.header.frame_id = stamp, cfg.world_frame
        self.crossers_pub.publish(crossers)
        goal = PoseStamped(pose=_pose(float(info['goal'][0]), float(info['goal'][1]), 0.0))
        goal.header.stamp, goal.header.frame_id = stamp, cfg.world_frame
        self.goal_pub.publish(goal)
        if cfg.oracle_steps > 0:  # crossers-major: crosser i's pose k steps ahead is poses[i * oracle_steps + k - 1]
            future = self.env.future_poses(cfg.oracle_steps)
            msg = PoseArray(poses=[_pose(*p) for p in future.reshape(-1, 3)])
            msg.header.stamp, msg.header.frame_id = stamp, cfg.world_frame
            self.future_pub.publish(msg)

    def _report(self) -> Report:
        """/diagnostics: step rate against the asked one, commands taken and rejected, episode outcomes."""
        cfg = self.params.config
        fresh = self._now() - self.command_time <= cfg.cmd_timeout
        recently, self._rejected_reported = self.cmd_rejected - self._rejected_reported, self.cmd_rejected
        values = {'episode': self.episode, 'sim_time_s': self._now(),
                  'step_rate_hz': self.step_rate.rate(time.monotonic()),
                  'target_step_rate_hz': cfg.step_rate * cfg.real_time_factor, 'cmd_vel_received': self.cmd_received,
                  'cmd_vel_rejected': self.cmd_rejected, 'command_fresh': fresh,
                  'parameters_rejected': self.params.rejected,
                  **{f'episodes_{k}': self.outcomes[k] for k in ('goal', 'collision', 'timeout')}}
        if recently:
            return Report(WARN, f'{recently} cmd_vel message(s) with NaN/inf rejected since the last report', values)
        return Report(OK, 'stepping' if fresh else 'stepping, no fresh cmd_vel: the ego stands still', values)

    def _camera_info(self) -> CameraInfo:
        cam = self.env.camera
        info = CameraInfo(width=cam.width, height=cam.height, distortion_model=cam.distortion_model)
        info.header.frame_id = self.params.config.frame_id
        info.k, info.d, info.p = list(cam.K), list(cam.D), list(cam.projection())
        info.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        return info

    def destroy_node(self) -> None:
        self.env.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node(SimNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
