#!/usr/bin/env bash
# The main job: set up, then explore the default world (maze) with the TARE
# planner and write the run's files and PNG render to results/run-maze/.
#   scripts/run.sh [WORLD] [extra oto_explore arguments, e.g. --method route]
source "$(dirname "$0")/lib/help.sh"
print_help_if_asked "$@"
set -euo pipefail
cd "$(dirname "$0")/.."
WORLD="${1:-maze}"
shift || true
scripts/setup.sh
build/bin/oto_explore --world "worlds/$WORLD.yaml" --method tare --seed 1 --out "results/run-$WORLD" --replace "$@"
echo "results in results/run-$WORLD/ (summary.json, metrics.csv, trajectory.csv, planner_cycles.csv, config.yaml, run.json, trajectory.png)"
