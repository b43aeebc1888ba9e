#!/usr/bin/env bash
# Sets up (packages + build), runs every test with ctest, then the regression
# run against tests/regression/baseline.json (scripts/regression.sh).
#   scripts/test.sh                     Release build in build/
#   scripts/test.sh --sanitize          AddressSanitizer + UBSan build in build-sanitize/, every test
#   scripts/test.sh --sanitize --unit   the same build, gtest programs only (labels unit and
#                                       scenario: planner, simulator and mini closed-loop tests;
#                                       not the cli_* tests, so the apps are not built). CI runs this.
source "$(dirname "$0")/lib/help.sh"
print_help_if_asked "$@"
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ "${1:-}" == "--sanitize" ]]; then
  unit=0
  case "${2:-}" in
    "") ;;
    --unit) unit=1 ;;
    *) echo "test.sh: unknown argument '$2'" >&2; exit 2 ;;
  esac
  build_args=() ctest_args=()
  [[ $unit -eq 1 ]] && build_args=(--target oto_gtest_programs) ctest_args=(-L 'unit|scenario')
  scripts/setup.sh --build-dir build-sanitize --sanitize "${build_args[@]}"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" "${ctest_args[@]}"
elif [[ -z "${1:-}" ]]; then
  scripts/setup.sh
  ctest --test-dir build --output-on-failure -j"$(nproc)"
  scripts/regression.sh build
else
  echo "test.sh: unknown argument '$1'" >&2; exit 2
fi
