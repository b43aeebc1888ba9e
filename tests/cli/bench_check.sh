#!/usr/bin/env bash
# oto_bench baseline / check / report on a synthetic bench folder (hand-written
# summary.json files, nothing is run): the baseline round-trips, each kind of
# regression is one violation line with exit 1, and the report has the
# paper's Table II beside ours, ">" for trials at the cap, and the same
# table.csv bytes every time.
#   tests/cli/bench_check.sh BUILD_BIN_DIR SOURCE_DIR
set -uo pipefail
BENCH="$1/oto_bench"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }

trial() {  # trial DIR WORLD METHOD SEED STATUS TIME DISTANCE COVERAGE COLLISIONS [SIM_TIME]
  mkdir -p "$1/$2/$3/seed-$4"
  cat > "$1/$2/$3/seed-$4/summary.json" <<JSON
{
  "world": "$2",
  "method": "$3",
  "seed": $4,
  "status": "$5",
  "exploration_time_s": $6,
  "distance_m": $7,
  "coverage": $8,
  "explored_volume_m3": 1000.000,
  "collisions": $9,
  "sim_time_s": ${10:-$6},
  "wall_time_s": 12.345,
  "planner_ms": {"median": 40.0, "p95": 90.0},
  "frontier_update_ms": {"median": 1.5, "p95": 3.0}
}
JSON
}
good() {  # the reference bench
  trial "$1" maze oto 1 complete 240.000 450.000 0.981000 0
  trial "$1" maze oto 2 complete 250.000 460.000 0.982000 0
  trial "$1" maze tare 1 complete 300.000 550.000 0.983000 0
  trial "$1" maze tare 2 complete 290.000 540.000 0.984000 0
}

good "$T/a"
"$BENCH" baseline --out "$T/a" > "$T/baseline.json" || fail "baseline exit $?"
[[ $(grep -c '"seed"' "$T/baseline.json") -eq 4 ]] || fail "baseline should list 4 trials: $(cat "$T/baseline.json")"
"$BENCH" check --out "$T/a" --baseline "$T/baseline.json" > "$T/out" 2>&1 && echo "ok   same bench passes: $(cat "$T/out")" \
  || fail "check of the baseline's own bench: $(cat "$T/out")"

expect_violations() {  # expect_violations NAME COUNT PATTERN
  "$BENCH" check --out "$T/b" --baseline "$T/baseline.json" > "$T/out" 2> "$T/err"
  local rc=$?
  if [[ $rc -ne 1 ]]; then fail "$1: exit $rc (want 1): $(cat "$T/out" "$T/err")"; return; fi
  if [[ $(wc -l < "$T/out") -ne $2 ]]; then fail "$1: want $2 lines: $(cat "$T/out")"; return; fi
  grep -q -- "$3" "$T/out" || { fail "$1: lacks '$3': $(cat "$T/out")"; return; }
  echo "ok   $1: $(head -1 "$T/out")"
}
fresh() { rm -rf "$T/b"; good "$T/b"; }

fresh; trial "$T/b" maze oto 1 complete 240.000 450.000 0.940000 0
expect_violations low_coverage 1 "maze/oto/seed-1: coverage 0.9400 < 0.95"
fresh; trial "$T/b" maze tare 2 complete 290.000 540.000 0.984000 2
expect_violations collision 1 "maze/tare/seed-2: 2 collisions"
fresh; trial "$T/b" maze oto 2 stuck 250.000 460.000 0.982000 0
expect_violations status 1 "maze/oto/seed-2: status stuck"
fresh; trial "$T/b" maze tare 1 complete 300.000 605.100 0.983000 0
expect_violations distance 1 "maze/tare/seed-1: distance 605.1 m is 10.0 % above"
fresh; trial "$T/b" maze oto 1 complete 270.000 450.000 0.981000 0
expect_violations time 1 "maze/oto/seed-1: time 270.0 s is 12.5 % above"
fresh; rm -rf "$T/b/maze/tare/seed-2"
expect_violations missing 1 "maze/tare/seed-2: in the baseline but not finished"
fresh; trial "$T/b" maze oto 1 time_cap 600.000 900.000 0.700000 1
expect_violations several 5 "maze/oto/seed-1: status time_cap"
# Within the limits: 9 % longer, 5 % shorter.
fresh; trial "$T/b" maze tare 1 complete 327.000 522.500 0.983000 0
"$BENCH" check --out "$T/b" --baseline "$T/baseline.json" > "$T/out" 2>&1 && echo "ok   within 10 %: passes" || fail "9 % longer should pass: $(cat "$T/out")"
# A trial folder without summary.json does not count as finished.
fresh; rm "$T/b/maze/oto/seed-2/summary.json"
expect_violations unfinished 1 "maze/oto/seed-2: in the baseline but not finished"
# Bad baselines: exit 2, one line.
echo '{"trials": [{"world": "maze"}]}' > "$T/bad.json"
"$BENCH" check --out "$T/a" --baseline "$T/bad.json" > /dev/null 2> "$T/err"; rc=$?
[[ $rc -eq 2 && $(wc -l < "$T/err") -eq 1 ]] && echo "ok   malformed baseline: $(cat "$T/err")" || fail "malformed baseline: exit $rc $(cat "$T/err")"
"$BENCH" check --out "$T/a" --baseline "$T/absent.json" > /dev/null 2> "$T/err"; rc=$?
[[ $rc -eq 2 ]] && echo "ok   missing baseline: $(cat "$T/err")" || fail "missing baseline: exit $rc"

# Report: Table II form, paper beside ours, OTO/TARE ratios, '>' at the cap.
good "$T/r"
trial "$T/r" maze gbp 1 time_cap 499.000 700.000 0.900000 0 500.000
trial "$T/r" maze gbp 2 complete 480.000 650.000 0.960000 0
"$BENCH" report --out "$T/r" --no-plots > "$T/out" 2>&1 || fail "report exit $?: $(cat "$T/out")"
grep -q "^maze,oto,2,245.000,250.000,240.000,455.000,460.000,450.000,0.981500,0.981000,0,2,0,0,0,$" "$T/r/table.csv" \
  || fail "oto row of table.csv: $(cat "$T/r/table.csv")"
grep -q "^maze,gbp,2,489.500,499.000,480.000,675.000,700.000,650.000,0.930000,0.900000,0,1,0,1,0,500.000$" "$T/r/table.csv" \
  || fail "gbp row of table.csv: $(cat "$T/r/table.csv")"
grep -q "| maze | gbp | 2 | >489.5 | >499.0 | 480.0 | >675.0 | >700.0 | 650.0 |" "$T/r/table.md" \
  || fail "gbp row of table.md: $(grep '| maze | gbp' "$T/r/table.md")"
grep -q "| maze (Scene1) | oto (Proposed) | 245.0 (240.0–250.0) | 242.8 (239.7–267.9) |" "$T/r/table.md" \
  || fail "paper comparison row: $(grep 'Scene1' "$T/r/table.md")"
# OTO/TARE: time 245/295 = 0.831 (paper 242.8/295.3 = 0.822), distance 455/545 = 0.835 (paper 0.826).
grep -q "| maze | 0.831 | 0.822 | 0.835 | 0.826 |" "$T/r/table.md" || fail "ratio row: $(grep -A4 'OTO/TARE' "$T/r/table.md")"
grep -q "^maze,oto,2,40.000,1.500$" "$T/r/timing.csv" || fail "timing.csv: $(cat "$T/r/timing.csv")"
# Time to coverage, from metrics.csv (sim time), on the exploration clock: gbp seed 1
# reaches 0.90 at 200 s sim time, 199 s after its first move (sim 500 s, exploration
# 499 s), and never 0.95; seed 2 reaches them at 100 and 300 s (medians 149.5 and 300);
# oto trials have no metrics.csv.
printf 'time_s,distance_m,explored_volume_m3,coverage,planner_ms\n0.0,0,1,0.10,0\n200.0,9,9,0.90,1\n499.0,9,9,0.94,1\n' \
  > "$T/r/maze/gbp/seed-1/metrics.csv"
printf 'time_s,distance_m,explored_volume_m3,coverage,planner_ms\n0.0,0,1,0.10,0\n100.0,9,9,0.91,1\n300.0,9,9,0.95,1\n' \
  > "$T/r/maze/gbp/seed-2/metrics.csv"
"$BENCH" report --out "$T/r" --no-plots > /dev/null 2>&1
grep -q "^maze,gbp,2,2,149.500,1,300.000$" "$T/r/coverage_time.csv" && grep -q "^maze,oto,2,0,,0,$" "$T/r/coverage_time.csv" \
  && grep -q "| maze | gbp | 149.5 | 2/2 | 300.0 | 1/2 |" "$T/r/table.md" \
  && echo "ok   time to coverage from metrics.csv" || fail "coverage_time.csv: $(cat "$T/r/coverage_time.csv")"
# A malformed metrics.csv: one line naming the file and row, exit 2.
cp -r "$T/r" "$T/m"
printf 'time_s,distance_m,explored_volume_m3,coverage,planner_ms\n0.0,0,1,0.1x,0\n' > "$T/m/maze/gbp/seed-2/metrics.csv"
"$BENCH" report --out "$T/m" --no-plots > /dev/null 2> "$T/err"; rc=$?
[[ $rc -eq 2 && $(wc -l < "$T/err") -eq 1 ]] && grep -q "seed-2/metrics.csv:2: not a number" "$T/err" \
  && echo "ok   malformed metrics.csv: $(cat "$T/err")" || fail "malformed metrics.csv: exit $rc $(cat "$T/err")"
cp "$T/r/table.csv" "$T/table.first"
"$BENCH" report --out "$T/r" --no-plots > /dev/null 2>&1
cmp "$T/table.first" "$T/r/table.csv" && echo "ok   report: Table II rows, '>' at the cap, paper beside ours, ratios, same bytes" \
  || fail "table.csv changed between two reports"

# The oracle's trials from another folder (--oracle-from): its row joins the table and
# each method is a multiple of it (oto 455 m / 364 m = 1.250; time 245 / 200 s = 1.225).
trial "$T/o" maze oracle 1 complete 200.000 364.000 0.990000 0
trial "$T/o" indoor oracle 1 complete 900.000 1000.000 0.990000 0
"$BENCH" report --out "$T/r" --oracle-from "$T/o" --no-plots > /dev/null 2>&1 || fail "report --oracle-from: exit $?"
grep -q "^maze,oracle,1,200.000," "$T/r/table.csv" && ! grep -q "^indoor," "$T/r/table.csv" \
  && grep -q "| maze | oto | 1.250 | 1.225 |" "$T/r/table.md" \
  && echo "ok   --oracle-from: the oracle row and the multiples of it" || fail "--oracle-from: $(cat "$T/r/table.csv")"
"$BENCH" report --out "$T/r" --oracle-from "$T/absent" --no-plots > /dev/null 2> "$T/err"; rc=$?
[[ $rc -eq 2 && $(wc -l < "$T/err") -eq 1 ]] && echo "ok   --oracle-from a missing folder: $(cat "$T/err")" \
  || fail "--oracle-from a missing folder: exit $rc $(cat "$T/err")"

[[ $fails -eq 0 ]] && echo "baseline, check and report behave" || echo "$fails failures"
exit $((fails > 0))
