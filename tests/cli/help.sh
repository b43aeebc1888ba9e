#!/usr/bin/env bash
# Every program answers --help and --version (exit 0; the version names the
# commit built), and every script answers --help at once, without side
# effects: no build, no packages, no files written in the tree.
#   tests/cli/help.sh BUILD_BIN_DIR SOURCE_DIR
set -uo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
fails=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }
commit=$(git -C "$SRC" rev-parse HEAD 2>/dev/null || echo unknown)

# Our programs; the google-benchmark ones (bench_sim, bench_atsp) keep that library's flags.
for p in oto_explore oto_bench oto_groundtruth oto_worldgen oto_tsp bench_frontier; do
  [[ $p == bench_frontier && ! -x $BIN/$p ]] && continue  # built with OTO_BUILD_BENCHMARKS only
  out=$("$BIN/$p" --help 2>&1); rc=$?
  [[ $rc -eq 0 ]] || fail "$p --help: exit $rc"
  grep -q "^Usage: $p" <<< "$out" || fail "$p --help: no usage line"
  out=$("$BIN/$p" --version 2>&1); rc=$?
  [[ $rc -eq 0 ]] || fail "$p --version: exit $rc"
  # The build records the commit it was built from; a tree with uncommitted
  # changes says so, and the commit may then be an older one than HEAD.
  grep -q "^$p [0-9.]* (commit [0-9a-f]\{40\}\|^$p [0-9.]* (commit unknown" <<< "$out" || fail "$p --version: '$out'"
  grep -q "commit $commit" <<< "$out" || grep -q "uncommitted" <<< "$out" || echo "note $p was built from another commit: $out"
done
"$BIN/oto_bench" run --help | grep -q -- "--worlds" || fail "oto_bench run --help lacks --worlds"

# Scripts: --help only prints. A marker file dates anything written after it.
marker=$(mktemp)
for s in "$SRC"/scripts/*.sh "$SRC"/scripts/*.sbatch "$SRC"/scripts/*.py; do
  name=${s#"$SRC"/}
  out=$(cd /tmp && timeout 10 "$s" --help 2>&1); rc=$?
  [[ $rc -eq 0 ]] || { fail "$name --help: exit $rc: $(head -2 <<< "$out")"; continue; }
  [[ -n $out ]] || fail "$name --help printed nothing"
done
# (Build folders are left out: other tests write there meanwhile.)
written=$(find "$SRC" -newer "$marker" -type f -not -path "*/.git/*" -not -path "$SRC/build*" 2>/dev/null | head -3)
[[ -z $written ]] || fail "scripts' --help wrote files: $written"
rm -f "$marker"

[[ $fails -eq 0 ]] && echo "every program and script answers --help (and the programs --version)" || echo "$fails failures"
exit $((fails > 0))
