#!/usr/bin/env bash
# CI regression run: oto and tare, 2 seeds each, on mini and maze (a few
# minutes on 2 cores), and the rough world's route without its ramp and
# platform (tests/regression/rough_doors.route.csv: every door of 0.75-1.0 m,
# clutter, kerbs, holes) driven by CMU's navigation stack
# (configs/local_planner.yaml), each checked against its committed baseline: fails
# on coverage < 0.95, any collision, any status but complete, or distance or
# time more than 10 % above the baseline. Expects a built tree (scripts/test.sh).
#   scripts/regression.sh [BUILD_DIR]        check
#   scripts/regression.sh [BUILD_DIR] --update   rewrite the baseline from a fresh run
source "$(dirname "$0")/lib/help.sh"
print_help_if_asked "$@"
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"

# run_and_check NAME BASELINE OTO_BENCH_ARGS...
run_and_check() {
  local name=$1 baseline=$2
  shift 2
  local out="$build/regression/$name"
  rm -rf "$out"
  "$build/bin/oto_bench" "$@" --jobs "$(nproc)" --out "$out" --no-render --no-plots
  if [[ "$update" == yes ]]; then
    mkdir -p "$(dirname "$baseline")"
    "$build/bin/oto_bench" baseline --out "$out" > "$baseline.tmp" && mv "$baseline.tmp" "$baseline"
    echo "wrote $baseline"
  else
    "$build/bin/oto_bench" check --out "$out" --baseline "$baseline"
  fi
}
update=no
[[ "${2:-}" == "--update" ]] && update=yes
rm -rf "$build/regression"
run_and_check planners tests/regression/baseline.json --worlds mini,maze --methods oto,tare --trials 2
run_and_check rough tests/regression/baseline_rough.json --worlds rough --methods route --trials 1 \
  --config configs/local_planner.yaml --explore-arg --route --explore-arg tests/regression/rough_doors.route.csv
