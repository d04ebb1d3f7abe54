#!/usr/bin/env bash
# `make demo`: the stack end to end on the embedded default (run with scripts/env.sh sourced; make does it).
#   1. prom_sim renders a few trajectories the shipped model never saw (seed 7; it was trained on seed 0);
#   2. camera_replay plays them as a camera would, into prom_predictor (the shipped model) and mpc_planner;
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

pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
model_args=()
[ -n "${PROM_DEMO_MODEL:-}" ] && model_args=(-p "model:=$PROM_DEMO_MODEL")
"$I/prom_predictor/lib/prom_predictor/node" --ros-args --params-file ros2_ws/config/prom_predictor.yaml \
  "${model_args[@]}" >"$out/prom_predictor.log" 2>&1 &
predictor=$!
pids+=($predictor)
"$I/mpc_planner/lib/mpc_planner/node" --ros-args --params-file ros2_ws/config/mpc_planner.yaml \
  >"$out/mpc_planner.log" 2>&1 &
pids+=($!)
python scripts/demo_monitor.py --out "$out" &
monitor=$!
sleep 4   # let the nodes load the model and discover each other
if ! kill -0 "$predictor" 2>/dev/null; then
  echo "demo: prom_predictor did not start:" >&2; cat "$out/prom_predictor.log" >&2; exit 1
fi

echo "demo: replaying $out/unseen through camera_replay → prom_predictor → mpc_planner"
timeout 300 "$I/camera_replay/lib/camera_replay/node" --ros-args --params-file ros2_ws/config/camera_replay.yaml \
  -p "source:=$out/unseen" -p wait_for_subscribers:=2 2>&1 | tee "$out/camera_replay.log"
sleep 2   # the last predictions and one more /diagnostics report
kill -INT "$monitor"
status=0
wait "$monitor" || status=$?
for name in prom_predictor mpc_planner; do
  if grep -q 'FATAL' "$out/$name.log"; then echo "demo: $name failed:"; cat "$out/$name.log"; status=1; fi
done
echo "demo: node logs in $out/"
exit $status
