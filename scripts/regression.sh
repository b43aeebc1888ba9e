#!/usr/bin/env bash
# CI regression run: oto and tare, 2 seeds each, on mini and maze (a few
# minutes on 2 cores), checked against the committed baseline: fails on
# coverage < 0.95, any collision, any status but complete, or distance or
# time more than 10 % above the baseline. Expects a built tree (scripts/test.sh).
#   scripts/regression.sh [BUILD_DIR]        check
#   scripts/regression.sh [BUILD_DIR] --update   rewrite the baseline from a fresh run
source "$(dirname "$0")/lib/help.sh"
print_help_if_asked "$@"
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
baseline=tests/regression/baseline.json
out="$build/regression"
rm -rf "$out"
"$build/bin/oto_bench" --worlds mini,maze --methods oto,tare --trials 2 --jobs "$(nproc)" \
  --out "$out" --no-render --no-plots
if [[ "${2:-}" == "--update" ]]; then
  mkdir -p "$(dirname "$baseline")"
  "$build/bin/oto_bench" baseline --out "$out" > "$baseline.tmp" && mv "$baseline.tmp" "$baseline"
  echo "wrote $baseline"
else
  "$build/bin/oto_bench" check --out "$out" --baseline "$baseline"
fi
