#!/usr/bin/env bash
# oto_bench on a Slurm cluster: one shard of the bench per array task, then a
# merge. The repository, its build and OUT must be on a file system that every
# node sees (the ground-truth cache too: $OTO_CACHE_DIR or ~/.cache/oto_explore).
#
#   cd /path/to/repo
#   jid=$(sbatch --parsable --array=1-8 scripts/bench_slurm.sbatch OUT maze,indoor,garage oto,tare 10 [OTO_BENCH_ARGS...])
#   # the merge step, once every shard has ended (afterany: a failed trial does
#   # not cost the others; merge reports what is missing):
#   sbatch --dependency=afterany:$jid --wrap "build/bin/oto_bench merge --out OUT/merged OUT/shard-*"
#   # merge exits 1 and lists the trials still to run: failed ones, and trials
#   # of other methods that ran past their world's cap (a shard cannot know the
#   # cap while the oto trials are spread over all shards; merge checks them
#   # against it). Run those where the merged folder is:
#   build/bin/oto_bench --resume --out OUT/merged --jobs 2
#
# The array must be a plain range 1-N (no step): task K runs shard K/N, the
# trials whose index i (world, method, seed order) has i % N == K-1. A task
# that is requeued resumes its shard (--resume).
#
# Methods that may run long without the cap (nbvp, gbp) are better run in two
# phases, so every shard knows the caps from the start:
#   phase 1: methods oto, then merge into OUT/oto-merged;
#   phase 2: the other methods with --caps-from OUT/oto-merged (extra
#            argument), out OUT2; then
#   oto_bench merge --out OUT/all OUT/oto-merged OUT2/shard-*
#
#SBATCH --job-name=oto_bench
#SBATCH --cpus-per-task=2
#SBATCH --mem-per-cpu=4G
#SBATCH --time=24:00:00
#SBATCH --output=slurm-oto_bench-%A_%a.out
[[ -z ${SLURM_JOB_ID:-} ]] && source "$(dirname "$0")/lib/help.sh" && print_help_if_asked "$@"
set -euo pipefail
if [[ $# -lt 4 ]]; then
  echo "usage: sbatch --array=1-N scripts/bench_slurm.sbatch OUT WORLDS METHODS TRIALS [OTO_BENCH_ARGS...]" >&2
  exit 2
fi
OUT="$1" WORLDS="$2" METHODS="$3" TRIALS="$4"
shift 4
: "${SLURM_ARRAY_TASK_ID:?run this with sbatch --array=1-N}"
REPO="${OTO_REPO:-${SLURM_SUBMIT_DIR:-$PWD}}"
BENCH="${OTO_BENCH:-$REPO/build/bin/oto_bench}"
MIN="${SLURM_ARRAY_TASK_MIN:-1}"
N="${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - MIN + 1))}"
K=$((SLURM_ARRAY_TASK_ID - MIN + 1))
JOBS="${SLURM_CPUS_PER_TASK:-1}"
cd "$REPO"
echo "oto_bench shard $K/$N on $(hostname), $JOBS trials at a time"
exec "$BENCH" --worlds "$WORLDS" --methods "$METHODS" --trials "$TRIALS" --jobs "$JOBS" \
  --shard "$K/$N" --out "$OUT/shard-$K" --resume "$@"
