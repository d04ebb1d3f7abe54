# prom_sim: every parameter with its default (see docs/prom_sim.md), e.g.
#   node --ros-args --params-file ros2_ws/config/prom_sim.yaml -p environment:=atrium_night
prom_sim:
  ros__parameters:
    environment: 'sim_lab'
    width: 320
    height: 240
    step_rate: 10.0
    real_time_factor: 1.0
    crossers: 1
    seed: 0
    max_steps: 400
    goal_distance: 3.5
    cmd_timeout: 0.5
    auto_reset: true
    publish_clock: true
    oracle_steps: 0
    frame_id: 'camera_optical_frame'
    world_frame: 'odom'
