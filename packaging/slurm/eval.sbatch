#!/usr/bin/env bash
# One array task = one shard of `lidarbench-cli eval`; its part directory is PARTS/part_NNNNN.
#   sbatch --array=0-15 eval.sbatch PARTS ALGO SOURCE [eval options…]
# then merge.sbatch (after all tasks succeeded) combines the parts. submit.sh does both.
#SBATCH --job-name=lidarbench-eval
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-N-1 eval.sbatch PARTS ALGO SOURCE ...}"
parts=${1:?usage: eval.sbatch PARTS ALGO SOURCE [eval options]}
shift
index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
exec "${LIDARBENCH_CLI:-lidarbench-cli}" eval "$@" --shard "$index/$SLURM_ARRAY_TASK_COUNT" \
  --out "$parts/$(printf 'part_%05d' "$index")"
