#!/usr/bin/env bash
# A series of oto_explore runs, two at a time, into OUT/<world>/<variant>/seed-<k>/
# (a finished run's directory is skipped, so re-running resumes).
#   scripts/run_series.sh OUT "maze indoor" "1 2 3" VARIANT...
# VARIANT is tare, oto, or oto:<ablation> for configs/ablation/<ablation>.yaml.
# Until the benchmark harness (oto_bench) lands, this is how the OTO-vs-TARE
# and ablation tables are produced; scripts/summarize_runs.py makes the tables.
source "$(dirname "$0")/lib/help.sh"
print_help_if_asked "$@"
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="$1"; WORLDS="$2"; SEEDS="$3"; shift 3
BIN="${OTO_EXPLORE:-build/bin/oto_explore}"
JOBS="${JOBS:-2}"
jobs_list=()
for w in $WORLDS; do
  for v in "$@"; do
    for s in $SEEDS; do
      dir="$OUT/$w/${v/:/-}/seed-$s"
      [ -f "$dir/summary.json" ] && continue
      case "$v" in
        tare) args="--method tare" ;;
        oto) args="--method oto --measure-full-frontier" ;;
        oto:*) args="--method oto --config configs/ablation/${v#oto:}.yaml" ;;
        *) echo "unknown variant $v" >&2; exit 2 ;;
      esac
      jobs_list+=("$BIN --world worlds/$w.yaml $args --seed $s --no-render --out $dir")
    done
  done
done
printf '%s\n' "${jobs_list[@]}" | xargs -P "$JOBS" -I{} sh -c '{} || echo "FAILED: {}" >&2'
