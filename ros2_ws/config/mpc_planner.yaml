# mpc_planner: every parameter with its default (see docs/mpc_planner.md), e.g.
#   node --ros-args --params-file ros2_ws/config/mpc_planner.yaml -p goal_x:=3.0
mpc_planner:
  ros__parameters:
    # node: rates, watchdog, goal, input checks
    control_rate: 20.0
    prediction_timeout: 0.5
    goal_x: 2.0
    goal_y: 0.0
    robot_frame: base_link
    goal_tolerance: 0.1
    horizon: 10
    latent_shape: [32, 8, 8]
    frame_encoding: mono8
    obstacle_predictor: prom_net
    # MPPI (names after nav2_mppi_controller)
    samples: 2000
    temperature: 0.3
    vx_std: 0.2
    wz_std: 0.4
    vx_max: 0.5
    vx_min: -0.1
    wz_max: 1.5
    ax_max: 1.0
    az_max: 3.0
    seed: 0
    # critics, selected by name
    critics: [goal, obstacles, area_growth, smoothness, prefer_forward]
    goal_weight: 20.0
    obstacle_weight: 20.0
    collision_cost: 1000.0
    area_growth_weight: 20.0
    smoothness_weight: 0.2
    prefer_forward_weight: 5.0
    # obstacle cost map (robot frame, per future step)
    robot_radius: 0.2
    inflation_radius: 0.4
    costmap_size: 6.0
    costmap_resolution: 0.05
    # camera mounting (intrinsics come from /camera/camera_info)
    camera_height: 0.3
    camera_pitch: 0.1396         # 8° down, as prom_sim's camera
    camera_x_offset: 0.0
    # foreground model
    foreground_threshold: 30
    background_frames: 30
    min_blob_pixels: 3
    track_frames: 5
