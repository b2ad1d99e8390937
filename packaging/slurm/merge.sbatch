#!/usr/bin/env bash
# The merge after a sharded array: combines every PARTS/part_* into OUT (lidarbench-cli merge checks that
# all N parts of one command are there, each once). Submit it with --dependency=afterok:ARRAY_JOB_ID.
#   sbatch --dependency=afterok:1234 --kill-on-invalid-dep=yes merge.sbatch OUT PARTS
#SBATCH --job-name=lidarbench-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
out=${1:?usage: merge.sbatch OUT PARTS}
parts=${2:?usage: merge.sbatch OUT PARTS}
shopt -s nullglob
dirs=("$parts"/part_*)
[ ${#dirs[@]} -gt 0 ] || { echo "merge.sbatch: no part directories in $parts" >&2; exit 1; }
exec "${LIDARBENCH_CLI:-lidarbench-cli}" merge "${dirs[@]}" --out "$out"
