#!/usr/bin/env bash
# Sets up (packages + build), runs every test with ctest, then the regression
# run against tests/regression/baseline.json (scripts/regression.sh).
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   AddressSanitizer + UBSan build in build-sanitize/
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ "${1:-}" == "--sanitize" ]]; then
  scripts/setup.sh --build-dir build-sanitize --sanitize
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)"
else
  scripts/setup.sh
  ctest --test-dir build --output-on-failure -j"$(nproc)"
  scripts/regression.sh build
fi
