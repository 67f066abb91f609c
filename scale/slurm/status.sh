#!/usr/bin/env bash
# The state of a run of submit.sh: every shard's latest task (COMPLETED, FAILED with its exit
# code and log, RUNNING, PENDING, ...), the merge job, the failed shards with the command that
# reruns them, and `ftarm merge --status` of the partial files (done, missing, estimate so far).
#
#   scale/slurm/status.sh DIR      exit 0: merged; 1: a shard failed; 3: still running
#
# Task states come from sacct where accounting is on, else from squeue/scontrol (which keep a
# finished job for MinJobAge seconds).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
dir=${1:?usage: status.sh DIR}
[ -f "$dir/jobs" ] || { echo "status.sh: $dir is not a run directory of submit.sh" >&2; exit 2; }
N=$(cat "$dir/shards")
FTARM=${FTARM:-$(command -v ftarm || true)}

# task_states JOB: lines "TASK STATE EXIT" for the tasks of array job JOB.
task_states() {
  local out
  if out=$(sacct -n -P -X -j "$1" -o JobID,State,ExitCode 2>/dev/null) && [ -n "$out" ]; then
    sed -n 's/^[0-9]*_\([0-9]*\)|\([A-Z_]*\)[^|]*|\(.*\)$/\1 \2 \3/p' <<<"$out"
    return
  fi
  squeue -h -r -t all -j "$1" -o '%K %T' 2>/dev/null | while read -r task state; do
    code=$(scontrol -o show job "${1}_$task" 2>/dev/null | grep -o 'ExitCode=[0-9:]*' | head -1)
    echo "$task $state ${code#ExitCode=}"
  done
}

# job_state JOB: the state of a plain job.
job_state() {
  local s
  s=$(sacct -n -P -X -j "$1" -o State 2>/dev/null | head -1 || true)
  [ -n "$s" ] || s=$(squeue -h -t all -j "$1" -o '%T' 2>/dev/null | head -1 || true)
  echo "${s:-UNKNOWN}"
}

declare -A state code
merge_job=
while read -r shards _array merge; do
  while read -r task st ec; do
    [ -n "$task" ] || continue
    state[$task]=$st
    code[$task]=$ec
  done < <(task_states "$shards")
  merge_job=$merge
done <"$dir/jobs"

echo "run $dir: ftarm $(tr '\n' ' ' <"$dir/command")($N shards)"
failed=()
running=0
for ((i = 0; i < N; i++)); do
  st=${state[$i]:-UNKNOWN}
  line="shard $i: $st"
  case $st in
    COMPLETED) ;;
    PENDING | RUNNING | CONFIGURING | COMPLETING | SUSPENDED) running=1 ;;
    *)
      failed+=("$i")
      line+=" (exit ${code[$i]:-?}); log $dir/logs/shard-$i.out"
      last=$(grep -m1 '^error' "$dir/logs/shard-$i.out" 2>/dev/null ||
        grep -v '^\s*$' "$dir/logs/shard-$i.out" 2>/dev/null | tail -1 || true)
      [ -z "$last" ] || line+=": $last"
      ;;
  esac
  echo "$line"
done
echo "merge: job $merge_job $(job_state "$merge_job")"
if [ -n "$FTARM" ] && compgen -G "$dir/parts/*.json" >/dev/null; then
  "$FTARM" merge --status "$dir/parts" || true
fi
if [ ${#failed[@]} -gt 0 ]; then
  list=$(IFS=,; echo "${failed[*]}")
  echo "failed shards: $list; rerun them alone with: $HERE/submit.sh --rerun $dir $list"
  exit 1
fi
[ "$running" = 0 ] && [ -f "$dir/result.json" ] && { echo "result: $dir/result.json"; exit 0; }
exit 3
