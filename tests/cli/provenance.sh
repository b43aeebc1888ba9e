#!/usr/bin/env bash
# Runs describe themselves: run.json names the format, the build (a commit,
# the libraries), the command line, the machine, the world's and the mesh's
# SHA-256 (as sha256sum computes them); progress lines go to stderr unless
# --quiet; a folder of a newer format is refused with one line, exit 2.
#   tests/cli/provenance.sh BUILD_BIN_DIR SOURCE_DIR
set -uo pipefail
BIN="$1"
SRC="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }
get() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval('d'+sys.argv[2]))" "$@"; }

# A fresh cache: the ground truth is computed, and says so on stderr.
"$BIN/oto_explore" --world "$SRC/worlds/mini.yaml" --method tare --seed 3 --out "$T/run" --cache-dir "$T/cache" \
  --no-render > "$T/stdout" 2> "$T/stderr" || fail "oto_explore exit $?"
grep -q "^oto_explore: computing ground truth: [0-9]* poses, 100 %" "$T/stderr" || fail "no ground-truth progress: $(cat "$T/stderr")"
grep -q $'\r' "$T/stderr" && fail "carriage returns in a log that is not a terminal"
R="$T/run/run.json"
[[ $(get "$R" '["format_version"]') == 2 ]] || fail "format_version"
[[ $(get "$R" '["program"]') == oto_explore ]] || fail "program"
[[ $(get "$R" '["build"]["commit"]') =~ ^([0-9a-f]{40}|unknown)$ ]] || fail "commit: $(get "$R" '["build"]["commit"]')"
[[ -n $(get "$R" '["build"]["libraries"]["Eigen"]') && -n $(get "$R" '["build"]["libraries"]["OctoMap"]') ]] || fail "libraries"
[[ $(get "$R" '["command_line"]') == *"--seed 3"* ]] || fail "command_line: $(get "$R" '["command_line"]')"
[[ $(get "$R" '["world"]["mesh_sha256"]') == $(sha256sum "$SRC/worlds/mini.obj" | cut -d' ' -f1) ]] || fail "mesh_sha256"
[[ $(get "$R" '["world"]["sha256"]') == $(sha256sum "$SRC/worlds/mini.yaml" | cut -d' ' -f1) ]] || fail "world sha256"
[[ $(get "$R" '["effective_config"]') == config.yaml && -f "$T/run/config.yaml" ]] || fail "effective_config"
[[ $(get "$R" '["machine"]["cores"]') -ge 1 ]] || fail "machine"

# --quiet: nothing on stderr (the ground truth now comes from the cache anyway).
"$BIN/oto_explore" --world "$SRC/worlds/mini.yaml" --method tare --seed 3 --out "$T/quiet" --cache-dir "$T/cache2" \
  --no-render --quiet > /dev/null 2> "$T/stderr" || fail "oto_explore --quiet exit $?"
[[ -s "$T/stderr" ]] && fail "--quiet wrote to stderr: $(cat "$T/stderr")"

# Bench folders: the manifest has its format; newer formats are refused.
B="$T/bench"
"$BIN/oto_bench" --worlds mini --methods tare --trials 1 --no-render --no-plots --out "$B" --cache-dir "$T/cache" \
  > /dev/null 2>&1 || fail "bench exit $?"
[[ $(get "$B/bench.json" '["format_version"]') == 2 ]] || fail "bench.json format_version"
grep -q "^- program: oto_bench [0-9.]* (commit" "$B/runs.md" || fail "runs.md lacks the program's build"
expect_refusal() {  # NAME PATTERN ARGS...
  local name="$1" pattern="$2"; shift 2
  "$BIN/oto_bench" "$@" > /dev/null 2> "$T/err"; local rc=$?
  [[ $rc -eq 2 && $(wc -l < "$T/err") -eq 1 ]] && grep -q -- "$pattern" "$T/err" \
    && echo "ok   $name: $(cat "$T/err")" || fail "$name: exit $rc: $(cat "$T/err")"
}
trial="$B/mini/tare/seed-1"
cp "$trial/run.json" "$T/run.json.saved"
sed -i 's/"format_version": 2/"format_version": 9/' "$trial/run.json"
expect_refusal newer_run_folder "run.json: run folder format 9 is newer" report --out "$B" --no-plots
cp "$T/run.json.saved" "$trial/run.json"
rm "$trial/run.json"  # a trial from before run.json: still read
"$BIN/oto_bench" report --out "$B" --no-plots > /dev/null 2>&1 || fail "a trial without run.json is not read"
sed -i 's/"format_version": 2/"format_version": 7/' "$B/bench.json"
expect_refusal newer_bench_folder "bench.json: bench folder format 7 is newer" --resume --out "$B"

[[ $fails -eq 0 ]] && echo "runs and benches describe themselves; newer formats refused" || echo "$fails failures"
exit $((fails > 0))
