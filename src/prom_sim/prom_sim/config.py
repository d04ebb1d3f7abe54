"""Settings of the prom_sim node: one dataclass, declared as ROS parameters by prom_common.params."""
from __future__ import annotations

from dataclasses import dataclass, field

from prom_common.params import param

from .environments import ENVIRONMENTS
from .odometry import OdometryNoise
from .scenarios import FAMILIES


@dataclass
class SimNodeConfig:
    environment: str = field(default='sim_lab', metadata=param(
        'Look of the world (floor, lights, clutter)', choices=tuple(sorted(ENVIRONMENTS)), read_only=True))
    width: int = field(default=320, metadata=param('Ego camera image width, pixels', min=16, max=1920, read_only=True))
    height: int = field(default=240, metadata=param('Ego camera image height, pixels', min=16, max=1080,
                                                    read_only=True))
    step_rate: float = field(default=10.0, metadata=param(
        'Simulation steps (camera frames) per simulated second; one /cmd_vel is held for 1/step_rate s',
        min=1.0, max=100.0, read_only=True))
    real_time_factor: float = field(default=1.0, metadata=param(
        'Simulated seconds per wall-clock second', min=0.05, max=20.0, read_only=True))
    crossers: int = field(default=1, metadata=param('Robots crossing the ego path under PID (without a family)',
                                                    min=0, max=8, read_only=True))
    family: str = field(default='', metadata=param(
        "Scenario family of the closed-loop benchmark (its crossers, goal and ego hold); '': SimEnv's own crossing",
        choices=('', *FAMILIES), read_only=True))
    seed: int = field(default=0, metadata=param('Seed of the first episode; episode k uses seed + k', min=0,
                                                read_only=True))
    max_steps: int = field(default=400, metadata=param('Steps before an episode is truncated', min=1,
                                                       read_only=True))
    goal_distance: float = field(default=3.5, metadata=param('Goal distance ahead of the ego start, m',
                                                             min=0.5, max=20.0, read_only=True))
    cmd_timeout: float = field(default=0.5, metadata=param(
        'Simulated seconds without /cmd_vel after which the ego is commanded to stop', min=0.0, max=60.0))
    auto_reset: bool = field(default=True, metadata=param('Start the next episode when one ends'))
    publish_clock: bool = field(default=True, metadata=param('Publish simulated time on /clock'))
    oracle_steps: int = field(default=0, metadata=param(
        'Publish the crossers\' ground-truth future poses this many steps ahead (0: off)', min=0, max=100))
    frame_id: str = field(default='camera_optical_frame', metadata=param('frame_id of the camera images',
                                                                         read_only=True))
    world_frame: str = field(default='odom', metadata=param('Frame of the ground-truth poses', read_only=True))
    # wheel odometry published on odom (noise and drift; all zero: ground truth, which prom_sim/ground_truth has)
    odom_linear_noise: float = field(default=OdometryNoise.linear_std, metadata=param(
        'Odometry: white noise on the measured forward speed (m/s, std per 20 ms step)', min=0.0, max=1.0,
        read_only=True))
    odom_angular_noise: float = field(default=OdometryNoise.angular_std, metadata=param(
        'Odometry: white noise on the measured turn rate (rad/s, std per 20 ms step)', min=0.0, max=1.0,
        read_only=True))
    odom_scale_error: float = field(default=OdometryNoise.linear_scale_std, metadata=param(
        'Odometry: spread (std) of the per-episode scale error of the forward speed (0.01 = 1 %)', min=0.0,
        max=0.5, read_only=True))
    odom_gyro_bias: float = field(default=OdometryNoise.angular_bias_std, metadata=param(
        'Odometry: spread (std) of the per-episode turn-rate bias (rad/s)', min=0.0, max=0.5, read_only=True))

    def odometry_noise(self) -> OdometryNoise:
        return OdometryNoise(self.odom_linear_noise, self.odom_angular_noise, self.odom_scale_error,
                             self.odom_gyro_bias)
