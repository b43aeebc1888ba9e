#!/usr/bin/env bash
# oto_bench shards run by GNU parallel, then merged; trials the merge could
# not take (failed, or other methods that ran past their world's cap, which a
# shard cannot know) are then run in the merged folder.
#   scripts/bench_parallel.sh OUT SHARDS JOBS_PER_SHARD OTO_BENCH_ARGS...
#   scripts/bench_parallel.sh results/bench 4 1 --worlds maze,indoor,garage --methods oto,tare --trials 10
# Shard K goes to OUT/shard-K, the merged bench (table.md, table.csv, plots/)
# to OUT/merged. Re-running the same command resumes every shard.
# On several machines: PARALLEL_HOSTS=host1,host2 (ssh logins; the repository
# and OUT at the same paths on each, e.g. NFS), e.g. SHARDS = 2 x hosts.
# GNU parallel: apt-get install parallel.
source "$(dirname "$0")/lib/help.sh"
print_help_if_asked "$@"
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $# -lt 4 ]]; then
  echo "usage: scripts/bench_parallel.sh OUT SHARDS JOBS_PER_SHARD OTO_BENCH_ARGS..." >&2
  exit 2
fi
OUT="$1" SHARDS="$2" JOBS="$3"
shift 3
BENCH="${OTO_BENCH:-$PWD/build/bin/oto_bench}"
command -v parallel > /dev/null || { echo "bench_parallel.sh: GNU parallel is not installed (apt-get install parallel)" >&2; exit 2; }
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
hosts=()
[[ -n "${PARALLEL_HOSTS:-}" ]] && hosts=(-S "$PARALLEL_HOSTS" --workdir "$PWD")
rc=0
parallel --will-cite --line-buffer --tag "${hosts[@]}" -j "$SHARDS" -q \
  "$BENCH" --shard "{}/$SHARDS" --jobs "$JOBS" --out "$OUT/shard-{}" --resume "$@" \
  ::: $(seq 1 "$SHARDS") || rc=$?
[[ $rc -ne 0 ]] && echo "bench_parallel.sh: $rc shards had failures; merging what finished" >&2
shards=()
for k in $(seq 1 "$SHARDS"); do [[ -d "$OUT/shard-$k" ]] && shards+=("$OUT/shard-$k"); done
if ! "$BENCH" merge --out "$OUT/merged" "${shards[@]}"; then
  echo "bench_parallel.sh: running what is left in $OUT/merged" >&2
  "$BENCH" --resume --out "$OUT/merged" --jobs "$((SHARDS * JOBS))"
fi
