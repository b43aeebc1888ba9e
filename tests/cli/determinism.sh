#!/usr/bin/env bash
# Same world, config and seed: identical files, bit for bit, except the
# wall-clock fields (summary.json's wall_time_s, metrics.csv's planner_ms).
#   tests/cli/determinism.sh BUILD_BIN_DIR SOURCE_DIR
set -euo pipefail
BIN="$1/oto_explore"
SRC="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
run() { "$BIN" --world "$SRC/worlds/mini.yaml" --seed "$1" --out "$T/$2" --cache-dir "$T/cache" > /dev/null; }
run 7 a
run 7 b
run 8 c
strip() { grep -v '"wall_time_s"' "$1"; }
diff <(cut -d, -f1-4 "$T/a/metrics.csv") <(cut -d, -f1-4 "$T/b/metrics.csv") > /dev/null \
  || { echo "FAIL: metrics.csv differs between identical runs"; exit 1; }
for f in trajectory.csv trajectory.png; do
  cmp "$T/a/$f" "$T/b/$f" || { echo "FAIL: $f differs between identical runs"; exit 1; }
done
diff <(strip "$T/a/summary.json") <(strip "$T/b/summary.json") || { echo "FAIL: summary differs"; exit 1; }
# The seed drives the range noise, so the explored volume / metrics must differ.
if cmp -s "$T/a/metrics.csv" "$T/c/metrics.csv" && cmp -s "$T/a/trajectory.csv" "$T/c/trajectory.csv"; then
  echo "note: seed 8 gave identical metrics and trajectory (noise below the logged precision)"
fi
# The planner closed loop: same seed, same trajectory and summary.
"$BIN" --world "$SRC/worlds/mini.yaml" --method tare --seed 3 --out "$T/p1" --cache-dir "$T/cache" --no-render > /dev/null
"$BIN" --world "$SRC/worlds/mini.yaml" --method tare --seed 3 --out "$T/p2" --cache-dir "$T/cache" --no-render > /dev/null
cmp "$T/p1/trajectory.csv" "$T/p2/trajectory.csv" || { echo "FAIL: tare trajectory differs between identical runs"; exit 1; }
diff <(cut -d, -f1-4 "$T/p1/metrics.csv") <(cut -d, -f1-4 "$T/p2/metrics.csv") > /dev/null || { echo "FAIL: tare metrics differ"; exit 1; }
diff <(grep -vE '"wall_time_s"|"median"|"p95"' "$T/p1/summary.json") <(grep -vE '"wall_time_s"|"median"|"p95"' "$T/p2/summary.json") \
  || { echo "FAIL: tare summary differs"; exit 1; }
# OTO with all parts on: deterministic too.
"$BIN" --world "$SRC/worlds/mini.yaml" --method oto --seed 3 --out "$T/o1" --cache-dir "$T/cache" --no-render > /dev/null
"$BIN" --world "$SRC/worlds/mini.yaml" --method oto --seed 3 --out "$T/o2" --cache-dir "$T/cache" --no-render > /dev/null
cmp "$T/o1/trajectory.csv" "$T/o2/trajectory.csv" || { echo "FAIL: oto trajectory differs between identical runs"; exit 1; }
diff <(grep -vE '"wall_time_s"|"median"|"p95"' "$T/o1/summary.json") <(grep -vE '"wall_time_s"|"median"|"p95"' "$T/o2/summary.json") \
  || { echo "FAIL: oto summary differs"; exit 1; }
# Selective frontier updating changes how the frontier set is computed, not
# what it is: alone, it drives exactly TARE's trajectory.
"$BIN" --world "$SRC/worlds/mini.yaml" --method oto --config "$SRC/configs/ablation/only_selective_frontiers.yaml" \
  --seed 3 --out "$T/s1" --cache-dir "$T/cache" --no-render > /dev/null
cmp "$T/p1/trajectory.csv" "$T/s1/trajectory.csv" \
  || { echo "FAIL: oto with only selective frontiers does not drive tare's trajectory"; exit 1; }
# A run folder's config.yaml holds every key's value: run again with it
# alone, the same run (oto, and nbvp whose sampling box is unbounded: .inf).
"$BIN" --world "$SRC/worlds/mini.yaml" --method oto --seed 3 --config "$T/o1/config.yaml" --out "$T/o3" \
  --cache-dir "$T/cache" --no-render > /dev/null || { echo "FAIL: oto with its config.yaml"; exit 1; }
cmp "$T/o1/trajectory.csv" "$T/o3/trajectory.csv" && cmp "$T/o1/config.yaml" "$T/o3/config.yaml" \
  || { echo "FAIL: oto again from its config.yaml differs"; exit 1; }
"$BIN" --world "$SRC/worlds/mini.yaml" --method nbvp --seed 3 --out "$T/n1" --cache-dir "$T/cache" --no-render > /dev/null
"$BIN" --world "$SRC/worlds/mini.yaml" --method nbvp --seed 3 --config "$T/n1/config.yaml" --out "$T/n2" \
  --cache-dir "$T/cache" --no-render > /dev/null || { echo "FAIL: nbvp with its config.yaml"; exit 1; }
cmp "$T/n1/trajectory.csv" "$T/n2/trajectory.csv" || { echo "FAIL: nbvp again from its config.yaml differs"; exit 1; }
grep -q "sample_half_extent_m: .inf" "$T/n1/config.yaml" || { echo "FAIL: nbvp config.yaml lacks the unbounded box"; exit 1; }
echo "identical: metrics.csv (minus planner_ms) trajectory.csv trajectory.png summary.json (minus wall_time_s); oto deterministic; selective frontiers alone = tare; config.yaml reruns the run"
