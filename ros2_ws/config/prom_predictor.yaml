# prom_predictor: every parameter with its default (see docs/prom_predictor.md), e.g.
#   node --ros-args --params-file ros2_ws/config/prom_predictor.yaml
prom_predictor:
  ros__parameters:
    model: ''                 # '' = the shipped models/prom_net_paper/card.json
    backend: onnxruntime
    threads: 2
    reliability: best_effort  # REP-2003 subscriber side; 'reliable' to match only reliable cameras
    depth: 5
    predict_rate: 0.0         # 0 = one prediction per newly resampled frame
    max_gap: 0.25
    float_max: 1.0
    publish_filmstrip: true
    self_evaluation: true
    diagnostics_period: 1.0
    input_timeout: 2.0
    stats_window: 200
