"""The planner's settings: one dataclass, the only list of defaults (the node declares its ROS parameters from it).

Units: metres, seconds, radians; the robot frame is REP-103 (x forward, y left, z up).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from prom_common.camera import mounting_field
from prom_common.params import param

from mpc_planner.critics import (
    AreaGrowthConfig,
    AreaGrowthCritic,
    GoalAngleConfig,
    GoalAngleCritic,
    GoalConfig,
    GoalCritic,
    ObstaclesConfig,
    ObstaclesCritic,
    PathAlignConfig,
    PathAlignCritic,
    PreferForwardConfig,
    PreferForwardCritic,
    SmoothnessConfig,
    SmoothnessCritic,
    critic,
    registered,
)


@dataclass
class PlannerConfig:
    # --- node: rates, watchdog, goal, input checks
    control_rate: float = field(default=20.0, metadata=param('Rate of the MPPI cycle and of /cmd_vel (Hz)',
                                                             min=1.0, max=100.0, read_only=True))
    plan_on_prediction: bool = field(default=False, metadata=param(
        'Also run a cycle as soon as a new prediction is accepted, and restart the control timer from it, so a '
        'command follows a prediction by one cycle, not up to a control period more; the timer goes on (watchdog, '
        'rate) while predictions are late or missing'))
    prediction_timeout: float = field(default=0.5, metadata=param(
        'No prediction newer than this (s, node clock) → zero velocity until fresh ones return', min=0.01, max=10.0))
    goal_x: float = field(default=2.0, metadata=param('Goal x in the robot frame at start-up (m); /goal_pose overrides',
                                                      min=-100.0, max=100.0))
    goal_y: float = field(default=0.0, metadata=param('Goal y in the robot frame at start-up (m)',
                                                      min=-100.0, max=100.0))
    robot_frame: str = field(default='base_link', metadata=param(
        'The robot frame: goals must be given in it, plans are published in it'))
    goal_tolerance: float = field(default=0.1, metadata=param('Within this distance of the goal the robot stops (m)',
                                                              min=0.0, max=5.0))
    horizon: int = field(default=10, metadata=param('Frames a prediction must carry (the model horizon)',
                                                    min=1, max=100))
    latent_shape: list[int] = field(default_factory=list, metadata=param(
        'Latent shape a prediction must carry (outermost first), to pin the model; empty (the default) = any, as no '
        'critic reads the latent. A prediction with no latent (latent_shape [], from a model-free predictor) is '
        'always taken'))
    frame_encoding: str = field(default='mono8', metadata=param('Encoding the predicted frames must have',
                                                                choices=('mono8', 'rgb8')))
    obstacle_predictor: str = field(default='prom_net', metadata=param(
        'Where future obstacles come from: the predicted frames, camera frames extrapolated at constant velocity, '
        'or the newest camera frame held still (reactive)',
        choices=('prom_net', 'constant_velocity', 'reactive'), read_only=True))

    # --- odometry and frames
    odom_frame: str = field(default='odom', metadata=param(
        'The odometry frame: goals may be given in it as well as in robot_frame'))
    odom_timeout: float = field(default=0.5, metadata=param(
        'Odometry older than this (s, node clock) → the pose is dead-reckoned from the commands', min=0.01,
        max=10.0))
    enable_stamped_cmd_vel: bool = field(default=False, metadata=param(
        'Publish cmd_vel as geometry_msgs/TwistStamped (stamped now, in robot_frame) instead of Twist',
        read_only=True))

    # --- MPPI (names and defaults after nav2_mppi_controller where they exist)
    time_steps: int = field(default=30, metadata=param(
        'Steps of the plan; it may reach past the forecast (see obstacle_extrapolation)', min=1, max=200))
    model_dt: float = field(default=0.1, metadata=param('Duration of one plan step (s)', min=0.01, max=1.0))
    samples: int = field(default=2000, metadata=param('Candidate control sequences per cycle (batch_size)',
                                                      min=2, max=20000))
    temperature: float = field(default=0.3, metadata=param('Softmax temperature of the sample weights',
                                                           min=1e-4, max=100.0))
    vx_std: float = field(default=0.2, metadata=param('Sampling noise of linear velocity (m/s)', min=0.0, max=5.0))
    wz_std: float = field(default=0.4, metadata=param('Sampling noise of angular velocity (rad/s)', min=0.0, max=10.0))
    noise_knot_steps: int = field(default=3, metadata=param(
        'The sampling noise is drawn every this many steps and interpolated linearly between them (smooth candidates '
        'and a third of the random numbers); 1: independent at every step, as Nav2', min=1, max=50))
    vx_max: float = field(default=0.5, metadata=param('Forward speed limit (m/s)', min=0.0, max=5.0))
    vx_min: float = field(default=-0.1, metadata=param('Reverse speed limit (m/s, ≤ 0)', min=-5.0, max=0.0))
    wz_max: float = field(default=1.5, metadata=param('Turn rate limit (rad/s)', min=0.0, max=10.0))
    ax_max: float = field(default=1.0, metadata=param('Linear acceleration limit (m/s²)', min=0.01, max=20.0))
    az_max: float = field(default=3.0, metadata=param('Angular acceleration limit (rad/s²)', min=0.01, max=50.0))
    turn_primitives: bool = field(default=True, metadata=param(
        'Add six fixed samples to every batch: turn at the limit left or right for 0.5, 1 or 1.5 s, then drive '
        'on at vx_max (a way out of local minima that Gaussian noise around the last plan does not find)'))
    seed: int = field(default=0, metadata=param('Seed of the sampling noise (runs are repeatable)', min=0,
                                                max=2**31 - 1))

    # --- critics, as Nav2 MPPI's: `critics` chooses those that score (at start-up, as Nav2 loads its critics) and
    # each owns its parameters `<name>.enabled` (on/off at run time), `<name>.cost_weight`, ... (its CriticConfig in
    # critics.py). The `critic(...)` fields below are the registry: a new critic is its class and config in
    # critics.py, and one line here (and its import).
    critics: list[str] = field(default_factory=lambda: list(ALL_CRITICS), metadata=param(
        'Critics loaded at start-up (as Nav2 loads its critics), by name; each then scores while <name>.enabled',
        read_only=True))
    goal: GoalConfig = critic(GoalCritic, GoalConfig)
    obstacles: ObstaclesConfig = critic(ObstaclesCritic, ObstaclesConfig)
    area_growth: AreaGrowthConfig = critic(AreaGrowthCritic, AreaGrowthConfig)
    path_align: PathAlignConfig = critic(PathAlignCritic, PathAlignConfig)
    goal_angle: GoalAngleConfig = critic(GoalAngleCritic, GoalAngleConfig)
    smoothness: SmoothnessConfig = critic(SmoothnessCritic, SmoothnessConfig)
    prefer_forward: PreferForwardConfig = critic(PreferForwardCritic, PreferForwardConfig)

    # --- the way round what blocks the straight path (mpc_planner/route.py)
    path_max_occupancy: float = field(default=0.07, metadata=param(
        'The straight path to the goal is blocked when more than this share of it is in collision, now and at '
        "the plan's end; then the critics follow a route round (Nav2's max_path_occupancy_ratio; 1: never)",
        min=0.0, max=1.0))
    detour_lookahead: float = field(default=1.0, metadata=param(
        'While the path is blocked, the critics steer for the point this far along the route round (m)',
        min=0.1, max=10.0))
    detour_patience: float = field(default=3.0, metadata=param(
        'Blocked now for this long, the route round is taken even where the path clears by the plan\'s end: an '
        'obstacle that stopped on the path, forecast to move on, is not waited for (s; 0: wait while it is forecast '
        'to clear)', min=0.0, max=60.0))

    # --- obstacles past the forecast, and out of view
    obstacle_extrapolation: str = field(default='tracked', metadata=param(
        "Obstacles after the forecast's last frame: moved on at the velocity seen over the forecast, along their "
        "track over the last forecasts' first frames (tracked; the forecast's velocity where no track is long "
        "enough yet), or held",
        choices=('constant_velocity', 'tracked', 'hold')))
    memory_timeout: float = field(default=3.0, metadata=param(
        'Obstacles that left the camera view stay in the cost (odometry frame, moving on) this long after they '
        'were last forecast (s; 0: no memory)', min=0.0, max=60.0))

    # --- obstacle cost map (robot frame, per future step)
    robot_radius: float = field(default=0.2, metadata=param('Robot radius: obstacles are inflated by it (m)',
                                                            min=0.0, max=5.0))
    inflation_radius: float = field(default=0.4, metadata=param(
        'Cost decays to zero this far beyond the robot radius (m)', min=0.0, max=5.0))
    costmap_size: float = field(default=6.0, metadata=param('Side of the square cost map centred on the robot (m)',
                                                            min=0.5, max=50.0))
    costmap_resolution: float = field(default=0.05, metadata=param('Cost map cell size (m)', min=0.005, max=1.0))

    # --- camera mounting on the robot (intrinsics come from /camera/camera_info); the defaults are prom_sim's
    # camera (0.3 m high, pitched 8° down), which the shipped model was trained on
    camera_height: float = mounting_field('camera_height')
    camera_pitch: float = mounting_field('camera_pitch')
    camera_x_offset: float = mounting_field('camera_x_offset')

    # --- foreground model
    foreground_threshold: int = field(default=30, metadata=param(
        'Grey-level difference from the background that counts as foreground', min=1, max=255))
    background_frames: int = field(default=30, metadata=param(
        'Frames in the background estimate (a per-pixel median over them)', min=1, max=500, read_only=True))
    background_compensation: bool = field(default=False, metadata=param(
        'Warp the background frames by the robot\'s own motion (odometry, then the plan) through the ground plane '
        'before the median, and to each predicted frame\'s planned pose: a background for a moving camera. Always done '
        'for a prediction conditioned on the planned motion (non-empty Prediction.motion); this setting is for the '
        'others, and for the constant_velocity and reactive predictors\' camera frames (warped to the newest one\'s '
        'view); it costs about 10 ms of CPU a prediction against 1 (30 frames warped for the median; '
        'scripts/bench/mpc_cycle.py)'))
    min_blob_pixels: int = field(default=3, metadata=param('Foreground blobs smaller than this are noise (pixels)',
                                                           min=1, max=10000))
    min_obstacle_height: float = field(default=0.0, metadata=param(
        'Foreground that reaches less than this high above the floor where it touches it (blob by blob, column by '
        'column) is not an obstacle: '
        'flat things (debris, markings, shadows) that the robot drives over (m, as Nav2\'s obstacle layer; 0: every '
        'blob)', min=0.0, max=2.0))
    track_frames: int = field(default=5, metadata=param(
        'Constant-velocity predictor: camera frames the velocity is fitted over', min=2, max=100, read_only=True))

    def validate(self) -> None:
        unknown = [c for c in self.critics if c not in ALL_CRITICS]
        if unknown:
            raise ValueError(f"critics: unknown {', '.join(unknown)}; choose from {', '.join(ALL_CRITICS)}")
        twice = sorted({c for c in self.critics if self.critics.count(c) > 1})
        if twice:
            raise ValueError(f"critics: {', '.join(twice)} named more than once")
        if any(d <= 0 for d in self.latent_shape):
            raise ValueError(f'latent_shape: {self.latent_shape} has a non-positive dimension')
        if self.costmap_resolution * 4 > self.costmap_size:
            raise ValueError('costmap_resolution: too coarse for costmap_size (fewer than 4 cells a side)')


ALL_CRITICS: list[str] = list(registered(PlannerConfig))   # in field order: the default `critics`
