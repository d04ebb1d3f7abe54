#!/usr/bin/env bash
# `make demo`: run the stack end to end on the embedded default. Run with scripts/env.sh sourced (make does it).
# Each capability extends this as it lands; today: every node starts, joins the graph and stops on Ctrl-C.
set -euo pipefail
cd "$(dirname "$0")/.."
install=ros2_ws/install
logdir=$(mktemp -d /tmp/prom-demo.XXXX)
pids=()
for pkg in camera_replay prom_predictor mpc_planner prom_sim; do
  "$install/$pkg/lib/$pkg/node" >"$logdir/$pkg.log" 2>&1 &
  pids+=($!)
done
sleep 3
python - <<'PY'
import rclpy
rclpy.init()
node = rclpy.create_node('demo_probe')
import time
deadline = time.monotonic() + 5
while time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.1)
names = sorted(n for n in node.get_node_names() if n != 'demo_probe')
print('nodes in the graph:', ', '.join(names))
node.destroy_node()
rclpy.shutdown()
PY
status=0
for pid in "${pids[@]}"; do kill -INT "$pid"; done
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
echo "demo: logs in $logdir"; cat "$logdir"/*.log
exit $status
