#!/usr/bin/env bash
# One array task = one shard of `lidarbench-cli sweep` (a block of the combinations); its part
# directory is PARTS/part_NNNNN.
#   sbatch --array=0-15 sweep.sbatch PARTS ALGO SOURCE… --vary KEY=LIST… [sweep options…]
# then merge.sbatch (after all tasks succeeded) combines the parts. submit.sh does both.
#SBATCH --job-name=lidarbench-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-N-1 sweep.sbatch PARTS ALGO SOURCE ...}"
parts=${1:?usage: sweep.sbatch PARTS ALGO SOURCE [sweep options]}
shift
index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
exec "${LIDARBENCH_CLI:-lidarbench-cli}" sweep "$@" --shard "$index/$SLURM_ARRAY_TASK_COUNT" \
  --out "$parts/$(printf 'part_%05d' "$index")"
