#!/usr/bin/env bash
# Copies what a finished bench folder says into a folder small enough to
# commit (results/paper/): the report (table.md, table.csv, timing.csv,
# trials.csv, coverage_time.csv), runs.md, bench.json, each world's cap,
# the plots, every trial's summary.json (the tree kept, so
# scripts/summarize_runs.py and `oto_bench report` still read it), and the
# OTO renders of the lowest seed per world, and each trial's metrics.csv and
# planner_cycles.csv thinned (below) so that the report and the plots can be
# made again from the copy. Trajectories, renders of other seeds and logs
# stay in the bench folder (about 3 MB per trial).
#   scripts/collect_results.sh BENCH_DIR OUT_DIR [ORACLE_BENCH_DIR]
# With ORACLE_BENCH_DIR (a bench of --methods oracle, see README), its
# summaries, thinned per-trial files and runs.md go to OUT_DIR/oracle/.
# Run `oto_bench report` on BENCH_DIR first (with --oracle-from
# ORACLE_BENCH_DIR if there is one). A README.md already in OUT_DIR is kept.
source "$(dirname "$0")/lib/help.sh"
print_help_if_asked "$@"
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

# metrics.csv: a row every 5 s of sim time, the last one, and the first rows
# at coverage 0.90 and 0.95, so the report's time-to-coverage is the same as
# from the full file. planner_cycles.csv: every 10th cycle and the last (the
# runtime plots are medians over 80 bins of a run: close, not identical).
thin_metrics() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) { if ($i == "time_s") t = i; if ($i == "coverage") c = i }
                     if (!t || !c) { print FILENAME ": no time_s or coverage column" > "/dev/stderr"; exit 3 }
                     print; next }
           { last = $0; keep = 0; b = int($t / 5)
             if (NR == 2 || b != bin) keep = 1
             if (!at90 && $c >= 0.90) { at90 = 1; keep = 1 }
             if (!at95 && $c >= 0.95) { at95 = 1; keep = 1 }
             if (keep) { print; bin = b; printed = NR } }
           END { if (NR > 1 && printed != NR) print last }' "$1"
}
thin_cycles() {
  awk 'NR == 1 || NR % 10 == 2 { print; printed = NR } { last = $0 } END { if (NR > 1 && printed != NR) print last }' "$1"
}
thin_trials() {  # thin_trials FROM TO: every trial's metrics.csv and planner_cycles.csv, thinned
  (cd "$1" && find . -path './logs' -prune -o -name summary.json -print) | while read -r f; do
    d=$(dirname "$f")
    if [[ -f "$1/$d/metrics.csv" ]]; then thin_metrics "$1/$d/metrics.csv" > "$2/$d/metrics.csv"; fi
    if [[ -f "$1/$d/planner_cycles.csv" ]]; then thin_cycles "$1/$d/planner_cycles.csv" > "$2/$d/planner_cycles.csv"; fi
  done
}
thin_trials "$bench" "$stage"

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
  thin_trials "$oracle" "$stage/oracle"  # the oracle's time-to-coverage rows need its metrics
fi

# A README written for the folder (the command, what the numbers say) stays.
[[ -f "$out/README.md" ]] && cp "$out/README.md" "$stage/README.md"
rm -rf "$out"
mv "$stage" "$out"
trap - EXIT
echo "collect_results.sh: $out ($(du -sh "$out" | cut -f1))"
