#!/usr/bin/env bash
# Copies what a finished bench folder says into a folder small enough to
# commit (results/paper/): the report (table.md, table.csv, timing.csv,
# trials.csv, coverage_time.csv), runs.md, bench.json, each world's cap,
# the plots, every trial's summary.json (the tree kept, so
# scripts/summarize_runs.py and `oto_bench report` still read it), and the
# OTO renders of the lowest seed per world. Trajectories, metrics and logs
# stay in the bench folder (about 5 MB per trial).
#   scripts/collect_results.sh BENCH_DIR OUT_DIR [ORACLE_BENCH_DIR]
# With ORACLE_BENCH_DIR (a bench of --methods oracle, see README), its
# summaries and runs.md go to OUT_DIR/oracle/. Run `oto_bench report` on
# BENCH_DIR first (with --oracle-from ORACLE_BENCH_DIR if there is one).
set -euo pipefail
if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: scripts/collect_results.sh BENCH_DIR OUT_DIR [ORACLE_BENCH_DIR]" >&2
  exit 2
fi
bench=$1 out=$2 oracle=${3:-}
for f in table.md table.csv timing.csv trials.csv coverage_time.csv runs.md bench.json; do
  [[ -f "$bench/$f" ]] || { echo "collect_results.sh: $bench/$f not found (run oto_bench report first)" >&2; exit 2; }
done
if [[ -n "$oracle" && ! -f "$oracle/runs.md" ]]; then
  echo "collect_results.sh: $oracle/runs.md not found (not a bench folder)" >&2
  exit 2
fi

# Build the copy next to OUT_DIR, then swap it in: an interrupted copy leaves OUT_DIR as it was.
stage="$out.tmp.$$"
rm -rf "$stage"
mkdir -p "$stage"
trap 'rm -rf "$stage"' EXIT
cp "$bench"/{table.md,table.csv,timing.csv,trials.csv,coverage_time.csv,runs.md,bench.json} "$stage/"
[[ -d "$bench/plots" ]] && { mkdir -p "$stage/plots"; cp "$bench"/plots/*.png "$stage/plots/" 2> /dev/null || true; }

copy_summaries() {  # copy_summaries FROM TO
  (cd "$1" && find . -path './logs' -prune -o \( -name summary.json -o -name cap.yaml \) -print) |
    while read -r f; do
      mkdir -p "$2/$(dirname "$f")"
      cp "$1/$f" "$2/$f"
    done
}
copy_summaries "$bench" "$stage"

# The OTO renders of each world's lowest seed.
mkdir -p "$stage/renders"
for world_dir in "$bench"/*/oto; do
  [[ -d "$world_dir" ]] || continue
  world=$(basename "$(dirname "$world_dir")")
  seed_dir=$(find "$world_dir" -maxdepth 1 -name 'seed-*' -type d | sort -t- -k2 -n | head -1)
  [[ -n "$seed_dir" ]] || continue
  for png in trajectory.png trajectory_oblique.png; do
    [[ -f "$seed_dir/$png" ]] && cp "$seed_dir/$png" "$stage/renders/${world}_oto_$(basename "$seed_dir")_$png"
  done
done

if [[ -n "$oracle" ]]; then
  mkdir -p "$stage/oracle"
  cp "$oracle/runs.md" "$oracle/bench.json" "$stage/oracle/"
  copy_summaries "$oracle" "$stage/oracle"
fi

rm -rf "$out"
mv "$stage" "$out"
trap - EXIT
echo "collect_results.sh: $out ($(du -sh "$out" | cut -f1))"
