#!/usr/bin/env bash
# oto_bench end to end on the mini world (tare, oto x 2 seeds, --no-render):
# the same table.csv from one whole bench, from 2 shards merged, and from a
# bench stopped by SIGTERM (signal forwarded to its trials, nothing
# half-written) then resumed; a stale staging folder and a trial folder
# without summary.json are cleaned up / run again; SIGINT stops a bench too,
# and a second bench in a busy folder is refused; the folder
# scripts/collect_results.sh makes of a bench remakes its report.
# With --cap-factor 0.5 tare hits the cap: ">" in table.md, and the sharded
# bench (which cannot know the cap) leaves tare out at merge until --resume.
# By default only the first seed renders.
#   tests/cli/bench.sh BUILD_BIN_DIR SOURCE_DIR
set -uo pipefail
BENCH="$1/oto_bench"
ROOT="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }
COMMON=(--worlds mini --methods tare,oto --trials 2 --no-render --cache-dir "$T/cache" --no-plots)

"$BENCH" "${COMMON[@]}" --jobs 2 --out "$T/whole" > "$T/whole.log" 2>&1 || { fail "whole bench exit $?"; cat "$T/whole.log"; }
[[ -f "$T/whole/table.csv" && -f "$T/whole/table.md" && -f "$T/whole/mini/cap.yaml" ]] || fail "whole bench lacks table.csv, table.md or mini/cap.yaml"
[[ $(tail -n +2 "$T/whole/table.csv" | wc -l) -eq 2 ]] || fail "table.csv should have 2 rows"
grep -q "time_cap_s:" "$T/whole/mini/cap.yaml" || fail "cap.yaml has no time_cap_s"
grep -q "mini: others capped at" "$T/whole.log" || fail "no cap announced: $(cat "$T/whole.log")"
for m in tare oto; do for s in 1 2; do
  [[ -f "$T/whole/mini/$m/seed-$s/summary.json" ]] || fail "whole: no summary for $m seed $s"
done; done
echo "ok   whole bench: $(tail -n +2 "$T/whole/table.csv" | cut -d, -f1-4 | tr '\n' ' ')"

# Two shards, then merge.
for k in 1 2; do
  "$BENCH" "${COMMON[@]}" --jobs 1 --shard "$k/2" --out "$T/shard-$k" > "$T/shard-$k.log" 2>&1 &
done
wait
"$BENCH" merge --out "$T/merged" "$T/shard-1" "$T/shard-2" --no-plots > "$T/merge.log" 2>&1 || { fail "merge exit $?"; cat "$T/merge.log"; }
cmp "$T/whole/table.csv" "$T/merged/table.csv" && echo "ok   2 shards merged: same table.csv" || fail "sharded table.csv differs from the whole one"

# SIGTERM after the first trial: forwarded, waited for, exit non-zero, finished trials kept.
"$BENCH" "${COMMON[@]}" --jobs 2 --out "$T/killed" > "$T/killed.log" 2>&1 &
pid=$!
# Wait for a finished trial and then for a trial that is running (both first
# trials may end together, and the next ones take a moment to start). A
# trial is finished once its folder holds summary.json; a running trial's
# staging folder (seed-N.partial-PID) gets one just before it ends.
finished_trial() {
  local f
  for f in "$T"/killed/mini/*/seed-*/summary.json; do
    [[ -f "$f" && "$f" != *.partial-* ]] && return 0
  done
  return 1
}
for _ in $(seq 1 600); do
  finished_trial && pgrep -f -- "--out $T/killed/" > /dev/null && break
  sleep 0.1
done
kill -TERM "$pid"
wait "$pid"; rc=$?
[[ $rc -ne 0 ]] && echo "ok   SIGTERM: exit $rc" || fail "SIGTERM: exit 0"
grep -q "killed by signal 15" "$T/killed.log" || fail "SIGTERM was not forwarded to a running trial: $(cat "$T/killed.log")"
pgrep -f -- "--out $T/killed/" > /dev/null && fail "oto_explore children still running after oto_bench exited"
compgen -G "$T/killed/mini/*/seed-*.partial-*" > /dev/null && fail "staging left behind"
for d in "$T"/killed/mini/*/seed-*; do [[ -f "$d/summary.json" ]] || fail "half-written trial $d"; done
# A stale staging folder and a trial folder without summary.json: cleaned and run again.
mkdir -p "$T/killed/mini/tare/seed-1.partial-99999" "$T/killed/mini/tare/seed-2"
echo junk > "$T/killed/mini/tare/seed-2/metrics.csv"
"$BENCH" "${COMMON[@]}" --jobs 2 --out "$T/killed" > "$T/nores.log" 2>&1; rc=$?
[[ $rc -eq 2 ]] || fail "re-running into a started bench without --resume: exit $rc (want 2)"
"$BENCH" "${COMMON[@]}" --jobs 2 --out "$T/killed" --resume > "$T/resume.log" 2>&1 || { fail "resume exit $?"; cat "$T/resume.log"; }
compgen -G "$T/killed/mini/*/seed-*.partial-*" > /dev/null && fail "stale staging folder not removed"
cmp "$T/whole/table.csv" "$T/killed/table.csv" && echo "ok   killed + --resume: same table.csv" || fail "resumed table.csv differs"
# runs.md keeps one entry per run: killed, refused (no --resume), resumed.
[[ $(grep -c "^## Run started" "$T/killed/runs.md") -eq 3 ]] || fail "runs.md should hold 3 runs: $(cat "$T/killed/runs.md")"
for how in "interrupted, exit 143" "refused to start, exit 2" "every trial finished, exit 0"; do
  grep -q "($how)" "$T/killed/runs.md" || fail "runs.md lacks '$how'"
done
grep -q "^- repository commit: " "$T/killed/runs.md" && grep -q "^- CPU: .*logical cores" "$T/killed/runs.md" || fail "runs.md lacks commit or CPU"
grep -q "Machines and code" "$T/killed/table.md" || fail "table.md lacks the runs section"
[[ $(grep -c "^# Shard" "$T/merged/runs.md") -eq 2 ]] && echo "ok   runs.md: one entry per run, shards' logs merged" || fail "merged runs.md should hold 2 shards"
# --resume of a finished bench runs nothing and gives the same table; report remakes it.
"$BENCH" --resume --out "$T/whole" --no-plots > "$T/again.log" 2>&1 || fail "resume of a finished bench: exit $?"
grep -q "\[" "$T/again.log" && fail "resume of a finished bench ran trials: $(cat "$T/again.log")"
cp "$T/whole/table.csv" "$T/table.before"
"$BENCH" report --out "$T/whole" > "$T/report.log" 2>&1 || fail "report exit $?"
cmp "$T/table.before" "$T/whole/table.csv" && echo "ok   report remakes the same table.csv" || fail "report changed table.csv"
if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
  for p in mini_progress mini_time_distance mini_runtime; do
    [[ -s "$T/whole/plots/$p.png" ]] || fail "no plots/$p.png: $(cat "$T/report.log")"
  done
  echo "ok   plots"
else
  grep -q "no plots" "$T/report.log" && echo "ok   no matplotlib: a note" || fail "no note without matplotlib"
fi

# The folder collect_results.sh makes to commit remakes the same report.
"$ROOT/scripts/collect_results.sh" "$T/whole" "$T/collected" > "$T/collect.log" 2>&1 || fail "collect_results.sh: exit $?: $(cat "$T/collect.log")"
"$BENCH" report --out "$T/collected" --no-plots > "$T/report-collected.log" 2>&1 || fail "report of the collected folder: exit $?"
[[ $(wc -l < "$T/collected/mini/oto/seed-1/metrics.csv") -lt $(wc -l < "$T/whole/mini/oto/seed-1/metrics.csv") ]] || fail "metrics.csv not thinned"
cmp "$T/whole/table.csv" "$T/collected/table.csv" && cmp "$T/whole/coverage_time.csv" "$T/collected/coverage_time.csv" \
  && echo "ok   collected folder: same table.csv and coverage_time.csv" || fail "collected folder's report differs"
echo "notes on this run" > "$T/collected/README.md"
"$ROOT/scripts/collect_results.sh" "$T/whole" "$T/collected" > "$T/collect2.log" 2>&1 || fail "collect_results.sh again: exit $?"
grep -q "notes on this run" "$T/collected/README.md" 2> /dev/null && echo "ok   collecting again keeps the folder's README.md" \
  || fail "collect_results.sh dropped the folder's README.md"

# SIGINT while the first trials run.
"$BENCH" "${COMMON[@]}" --jobs 2 --out "$T/int" > "$T/int.log" 2>&1 &
pid=$!
for _ in $(seq 1 300); do compgen -G "$T/int/logs/mini/oto/seed-*.log" > /dev/null && break; sleep 0.1; done
"$BENCH" "${COMMON[@]}" --jobs 2 --out "$T/int" --resume > "$T/int2.log" 2>&1; rc=$?
[[ $rc -eq 2 ]] && grep -q "another oto_bench is running" "$T/int2.log" \
  && echo "ok   a second bench in the same folder: refused" || fail "second bench in a busy folder: exit $rc $(cat "$T/int2.log")"
kill -INT "$pid"
wait "$pid"; rc=$?
[[ $rc -eq 130 ]] && echo "ok   SIGINT: exit 130" || fail "SIGINT: exit $rc (want 130)"
pgrep -f -- "--out $T/int/" > /dev/null && fail "children still running after SIGINT"

# The cap: at 0.5 x oto's time tare stops early (">" in table.md). Shards
# cannot know the cap: merge leaves tare out, --resume runs it capped.
CAP=(--worlds mini --methods tare,oto --trials 1 --cap-factor 0.5 --no-render --cache-dir "$T/cache" --no-plots)
"$BENCH" "${CAP[@]}" --jobs 2 --out "$T/cap" > "$T/cap.log" 2>&1 || { fail "capped bench exit $?"; cat "$T/cap.log"; }
grep -q "^mini,tare,1,.*,1,0,[0-9.]*$" "$T/cap/table.csv" || fail "tare did not hit the cap: $(cat "$T/cap/table.csv")"
grep -q "| mini | tare | 1 | >" "$T/cap/table.md" && echo "ok   cap: tare shows as '>'" || fail "table.md lacks '>' for the capped tare"
for k in 1 2; do "$BENCH" "${CAP[@]}" --shard "$k/2" --out "$T/cap-$k" > /dev/null 2>&1 || fail "cap shard $k"; done
"$BENCH" merge --out "$T/cap-merged" "$T/cap-1" "$T/cap-2" --no-plots > "$T/cap-merge.log" 2>&1; rc=$?
[[ $rc -eq 1 ]] || fail "merge with a trial past the cap: exit $rc (want 1)"
[[ -e "$T/cap-merged/mini/tare/seed-1" ]] && fail "merge took tare past the cap"
"$BENCH" --resume --out "$T/cap-merged" --jobs 2 --no-plots > "$T/cap-resume.log" 2>&1 || fail "resume after merge: exit $?"
cmp "$T/cap/table.csv" "$T/cap-merged/table.csv" && echo "ok   cap: shards + merge + resume = whole" || fail "capped tables differ"

# Every method of oto_explore runs under the bench (the example planner too);
# the oracle gets its own section.
# With renders: the methods' renders side by side (plots/mini_methods.png).
"$BENCH" --worlds mini --methods oto,nbvp,gbp,oracle,nearest_frontier --trials 1 --cache-dir "$T/cache" \
  --out "$T/all" > "$T/all.log" 2>&1 || fail "bench of every method: exit $?"
if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
  [[ -s "$T/all/plots/mini_methods.png" ]] && echo "ok   renders side by side" || fail "no plots/mini_methods.png: $(cat "$T/all/plots/plot.log")"
fi
[[ $(tail -n +2 "$T/all/table.csv" | wc -l) -eq 5 ]] || fail "table.csv should have 5 rows: $(cat "$T/all/table.csv")"
grep -q "## Against the oracle" "$T/all/table.md" && grep -q "^| mini | nbvp | [0-9.]* | [0-9.]* |$" "$T/all/table.md" \
  && echo "ok   nbvp, gbp, oracle: in the table, as multiples of the oracle" || fail "no oracle section for nbvp in table.md"

# Renders by default only for each world and method's first seed (what the figures use).
"$BENCH" --worlds mini --methods tare --trials 2 --seed-base 3 --cache-dir "$T/cache" --no-plots \
  --out "$T/renders" > "$T/renders.log" 2>&1 || fail "bench with renders: exit $?"
[[ -s "$T/renders/mini/tare/seed-3/trajectory.png" && -f "$T/renders/mini/tare/seed-4/summary.json" \
  && ! -e "$T/renders/mini/tare/seed-4/trajectory.png" ]] && grep -q '"renders": "first"' "$T/renders/bench.json" \
  && echo "ok   renders: the first seed only" || fail "renders: want seed-3 rendered and seed-4 not"
# A manifest from before the key, of a bench run with --no-render: read as
# "none"; --resume --renders all overrides it for the trial run again.
/usr/bin/python3 - "$T/renders/bench.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
del m["renders"]
m["explore_args"].append("--no-render")
json.dump(m, open(sys.argv[1], "w"))
PY
rm -rf "$T/renders/mini/tare/seed-4"
"$BENCH" --resume --renders all --out "$T/renders" --no-plots > "$T/renders2.log" 2>&1 || fail "resume with --renders all: exit $?"
[[ -s "$T/renders/mini/tare/seed-4/trajectory.png" ]] && grep -q '"renders": "all"' "$T/renders/bench.json" \
  && ! grep -q -- '"--no-render"' "$T/renders/bench.json" \
  && echo "ok   renders: an old --no-render manifest, overridden on resume" || fail "renders: resume of an old manifest"

[[ $fails -eq 0 ]] && echo "bench: whole = shards merged = killed + resumed; cap applied" || echo "$fails failures"
exit $((fails > 0))
