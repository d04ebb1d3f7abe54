#!/usr/bin/env bash
# `make demo`: the stack end to end on the embedded default (run with scripts/env.sh sourced; make does it).
#   1. prom_sim renders a few trajectories the shipped model never saw (seed 7; it was trained on seed 0);
#   2. `ros2 run prom_bringup stack` plays them through camera_replay, as a camera would, into prom_predictor (the
#      shipped model) and mpc_planner;
#   3. scripts/demo_monitor.py watches the topics and prints what came out.
# PROM_DEMO_MODEL=<card.json> runs another model; PROM_DEMO_VIDEOS sets how many trajectories are played.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${PROM_DEMO_OUT:-.demo}
I=ros2_ws/install
mkdir -p "$out"
export ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-$(shuf -i 1-100 -n 1)} ROS_AUTOMATIC_DISCOVERY_RANGE=${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}

echo "demo: rendering ${PROM_DEMO_VIDEOS:-2} unseen trajectories with prom_sim (MuJoCo) into $out/unseen"
rm -rf "$out/unseen"
"$I/prom_sim/lib/prom_sim/generate" --preset paper --out "$out/unseen" --seed 7 --limit "${PROM_DEMO_VIDEOS:-2}" \
  --max-seconds 8 --quiet

python scripts/demo_monitor.py --out "$out" &
monitor=$!
trap 'kill -INT "$monitor" 2>/dev/null || true' EXIT
model_args=()
[ -n "${PROM_DEMO_MODEL:-}" ] && model_args=("model:=$PROM_DEMO_MODEL")

# The stack as `ros2 launch prom_bringup stack.launch.py` starts it; the replay holds its first frame until the
# predictor and the monitor listen, and the runner stops every node once the replay has played the footage.
echo "demo: replaying $out/unseen through camera_replay → prom_predictor → mpc_planner"
status=0
timeout 300 "$I/prom_bringup/lib/prom_bringup/stack" "source:=$out/unseen" wait_for_subscribers:=2 \
  "${model_args[@]}" 2>&1 | tee "$out/stack.log" || status=$?
kill -INT "$monitor"
wait "$monitor" || status=$?
trap - EXIT
if grep -q 'FATAL' "$out/stack.log"; then echo "demo: a node failed (see $out/stack.log)"; status=1; fi
echo "demo: node logs in $out/stack.log"
exit $status
