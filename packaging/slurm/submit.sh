#!/usr/bin/env bash
# Submits a sharded lidarbench-cli eval, run or sweep to Slurm: a job array (one task per shard, each
# writing a part directory) and a merge job that runs only when every task succeeded.
#
#   submit.sh [--shards N] [--parts DIR] [--max-running K] [--sbatch-option OPT]... [--wait] \
#             eval|run|sweep ARGS... --out DIR
#
# --out DIR is the merged result (as the unsharded command would write it); the parts go to
# DIR.parts (or --parts), their logs to PARTS/logs. --wait blocks until the merge has finished and exits
# with its status. LIDARBENCH_CLI names the executable on the compute nodes (default: lidarbench-cli
# on PATH); the jobs inherit the submitting environment and working directory.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "$0")")" && pwd)
usage() {
  sed -n '5,6p' "$0" | sed 's/^# \{0,3\}//' >&2
  exit 2
}
die() {
  echo "submit.sh: $*" >&2
  exit 2
}

shards=4 parts="" max_running="" wait=() sbatch_opts=()
while [ $# -gt 0 ]; do
  case $1 in
    --shards) shards=${2:?}; shift 2 ;;
    --shards=*) shards=${1#*=}; shift ;;
    --parts) parts=${2:?}; shift 2 ;;
    --parts=*) parts=${1#*=}; shift ;;
    --max-running) max_running=${2:?}; shift 2 ;;
    --max-running=*) max_running=${1#*=}; shift ;;
    --sbatch-option) sbatch_opts+=("${2:?}"); shift 2 ;;
    --sbatch-option=*) sbatch_opts+=("${1#*=}"); shift ;;
    --wait) wait=(--wait); shift ;;
    -h|--help) usage ;;
    eval|run|sweep) break ;;
    *) die "unknown option or command '$1' (the command is eval, run or sweep)" ;;
  esac
done
[ $# -gt 0 ] || usage
command=$1
shift
[[ $shards =~ ^[1-9][0-9]*$ ]] || die "--shards: '$shards' must be a positive integer"
[ -z "$max_running" ] || [[ $max_running =~ ^[1-9][0-9]*$ ]] || die "--max-running must be a positive integer"

# The command's --out is the merged result; each array task gets its own part directory instead.
out="" args=()
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=${2:?--out needs a directory}; shift 2 ;;
    --out=*) out=${1#*=}; shift ;;
    --shard|--shard=*) die "--shard is set per array task; give --shards N to submit.sh" ;;
    *) args+=("$1"); shift ;;
  esac
done
[ -n "$out" ] || die "$command: --out DIR (the merged result) is required"
out=$(realpath -m -- "$out")
parts=$(realpath -m -- "${parts:-$out.parts}")
[ ! -e "$out" ] || die "$out already exists"
if [ -d "$parts" ] && [ -n "$(ls -A "$parts")" ]; then
  die "$parts is not empty (parts of an earlier submission?)"
fi
mkdir -p "$parts/logs"

array=$(sbatch --parsable --array="0-$((shards - 1))${max_running:+%$max_running}" \
  --output="$parts/logs/%x-%A_%a.out" "${sbatch_opts[@]}" "$here/$command.sbatch" "$parts" "${args[@]}")
array=${array%%;*}
echo "submitted $command array job $array ($shards shards, parts in $parts)"
status=0
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$parts/logs/%x-%j.out" "${sbatch_opts[@]}" "${wait[@]}" "$here/merge.sbatch" "$out" "$parts") \
  || status=$?
echo "submitted merge job ${merge%%;*} -> $out"
if [ ${#wait[@]} -gt 0 ] && [ $status -ne 0 ]; then
  echo "submit.sh: the $command shards or their merge failed (exit $status); logs in $parts/logs" >&2
fi
exit $status
