#!/usr/bin/env bash
# The whole closed-loop grid, breadth first and resumable: every family × policy up to 20 episodes, then 40, … 100,
# so that a run stopped at any point has comparable counts everywhere. Each step resumes from the committed logs
# (docs/results/closed_loop/<environment>-<family>-tracked-patience-3.jsonl on the planner's defaults) and rewrites
# docs/results/closed_loop.{json,md,png}.
#   scripts/bench/closed_loop_grid.sh                       # every family, every policy (hours on 2 cores)
#   FAMILIES="ahead maneuver" POLICIES=mpc_prom_net,mpc_constant_velocity scripts/bench/closed_loop_grid.sh
#   ENVIRONMENTS="atrium_day pavement" FAMILIES=ahead STEPS=20 scripts/bench/closed_loop_grid.sh
cd "$(dirname "$0")/../.." || exit 1
source scripts/env.sh   # before `set -u`: colcon's setup.bash reads unset variables
set -euo pipefail
FAMILIES=${FAMILIES:-"ahead still_start maneuver side two"}
POLICIES=${POLICIES:-mpc_oracle,mpc_prom_net,mpc_constant_velocity,mpc_reactive,mpc_optical_flow,mpc_oracle_in_view,mpc_blind,straight}
STEPS=${STEPS:-"20 40 60 80 100"}
WORKERS=${WORKERS:-1}
ENVIRONMENTS=${ENVIRONMENTS:-sim_lab}
for n in $STEPS; do
  for environment in $ENVIRONMENTS; do
    for family in $FAMILIES; do
      python scripts/bench/closed_loop.py --environment "$environment" --family "$family" --policies "$POLICIES" \
        --episodes "$n" --workers "$WORKERS"
    done
  done
done
