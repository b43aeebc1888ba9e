#!/usr/bin/env bash
# Bad arguments to oto_bench: one line on stderr naming the argument, exit
# code 2, no output folder, nothing run.
#   tests/cli/bench_args.sh BUILD_BIN_DIR SOURCE_DIR
set -uo pipefail
BENCH="$1/oto_bench"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0

expect_fail() {  # expect_fail NAME PATTERN ARGS... (ARGS include --out)
  local name="$1" pattern="$2"; shift 2
  "$BENCH" "$@" > "$T/stdout" 2> "$T/stderr"
  local rc=$? lines
  lines=$(wc -l < "$T/stderr")
  if [[ $rc -ne 2 ]]; then echo "FAIL $name: exit $rc (want 2)"; cat "$T/stderr" "$T/stdout"; fails=$((fails+1)); return; fi
  if [[ $lines -ne 1 ]]; then echo "FAIL $name: $lines lines on stderr"; cat "$T/stderr"; fails=$((fails+1)); return; fi
  if ! grep -q -- "$pattern" "$T/stderr"; then echo "FAIL $name: stderr lacks '$pattern': $(cat "$T/stderr")"; fails=$((fails+1)); return; fi
  if [[ -e "$T/out" ]]; then echo "FAIL $name: output folder created"; rm -rf "$T/out"; fails=$((fails+1)); return; fi
  echo "ok   $name: $(cat "$T/stderr")"
}

OK=(--worlds mini --methods tare --trials 1 --no-render --out "$T/out")
expect_fail unknown_world "--worlds" --worlds moon --methods tare --trials 1 --out "$T/out"
expect_fail missing_world_file "--worlds" --worlds "$T/absent.yaml" --methods tare --trials 1 --out "$T/out"
expect_fail unknown_method "--methods" --worlds mini --methods teleport --trials 1 --out "$T/out"
expect_fail unknown_variant "--methods" --worlds mini --methods oto:ablation/no_such_part --trials 1 --out "$T/out"
expect_fail twice_method "--methods" --worlds mini --methods tare,tare --trials 1 --out "$T/out"
expect_fail empty_method "--methods" --worlds mini --methods tare, --trials 1 --out "$T/out"
expect_fail trials_zero "--trials" --worlds mini --methods tare --trials 0 --out "$T/out"
expect_fail trials_negative "--trials" --worlds mini --methods tare --trials -3 --out "$T/out"
expect_fail trials_text "--trials" --worlds mini --methods tare --trials ten --out "$T/out"
expect_fail jobs_zero "--jobs" "${OK[@]}" --jobs 0
expect_fail jobs_negative "--jobs" "${OK[@]}" --jobs -1
expect_fail shard_k_above_n "--shard" "${OK[@]}" --shard 3/2
expect_fail shard_zero "--shard" "${OK[@]}" --shard 0/2
expect_fail shard_no_slash "--shard" "${OK[@]}" --shard 2
expect_fail shard_text "--shard" "${OK[@]}" --shard a/b
expect_fail shard_n_zero "--shard" "${OK[@]}" --shard 1/0
expect_fail cap_factor_zero "--cap-factor" "${OK[@]}" --cap-factor 0
expect_fail seed_base_text "--seed-base" "${OK[@]}" --seed-base x
expect_fail renders_unknown "--renders" "${OK[@]}" --renders some
expect_fail missing_config "--config" "${OK[@]}" --config "$T/absent.yaml"
expect_fail bad_explore "--oto-explore" "${OK[@]}" --oto-explore "$T/absent"
expect_fail unknown_flag "--speed" "${OK[@]}" --speed 3
expect_fail missing_value "--jobs" "${OK[@]}" --jobs
expect_fail no_out "--out" --worlds mini --methods tare --trials 1
expect_fail no_trials "--trials" --worlds mini --methods tare --out "$T/out"
touch "$T/file"
expect_fail unwritable_out "--out" --worlds mini --methods tare --trials 1 --out "$T/file/sub"
expect_fail out_is_file "--out" --worlds mini --methods tare --trials 1 --out "$T/file"
expect_fail report_no_dir "--out" report --out "$T/out"
expect_fail merge_no_shard "merge" merge --out "$T/out" "$T/absent"
expect_fail check_no_baseline "--baseline" check --out "$T"
expect_fail check_bad_option "--shard" check --out "$T" --baseline x --shard 1/2

[[ $fails -eq 0 ]] && echo "all bad arguments rejected" || echo "$fails failures"
exit $((fails > 0))
