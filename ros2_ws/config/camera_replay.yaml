# camera_replay: every parameter with its default (see docs/camera_replay.md); `source` must be given, e.g.
#   node --ros-args --params-file ros2_ws/config/camera_replay.yaml -p source:=data/arm
camera_replay:
  ros__parameters:
    source: ''
    source_kind: auto
    topic: ''
    select: ''
    rate: 1.0
    fps: -1.0
    loop: false
    start_offset: 0.0
    publish_clock: false
    encoding: passthrough
    width: 0
    height: 0
    frame_id: ''
    # camera_k: [fx, 0, cx, 0, fy, cy, 0, 0, 1]   # unset = from the ARM manifest or bag, else uncalibrated
    # camera_d: [k1, k2, t1, t2, k3]
    distortion_model: plumb_bob
    qos_depth: 10
    qos_reliability: reliable
    decode_ahead: 0
    wait_for_subscribers: 0
