#!/usr/bin/env bash
# Submits an ftarm study as a Slurm job array of shards plus a merge job chained with
# --dependency=afterok, and prints the job ids and where the result will be.
#
#   scale/slurm/submit.sh STUDY ARGS...        e.g. workspace --positions 3000 --orientations 8
#   scale/slurm/submit.sh --rerun DIR I[,J...] reruns those shards of the run in DIR alone,
#                                               with a new merge job after them
#
# Environment: SHARDS (N, default 4), FTARM (the ftarm binary, default `ftarm` on PATH; give an
# absolute path), FTARM_RUN_DIR (default ./ftarm-run-STUDY-DATE), FTARM_MERGE_ARGS (extra
# options of the merge: --csv F, --plot F, --no-timings), SBATCH_ARGS (extra sbatch options
# for both jobs: --partition, --time, --cpus-per-task, ...). See scale/slurm/status.sh.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
die() { echo "submit.sh: $*" >&2; exit 2; }
command -v sbatch >/dev/null || die "sbatch not found (is this a Slurm login node?)"

# shellcheck disable=SC2086  # SBATCH_ARGS is a list of options
submit() { sbatch --parsable ${SBATCH_ARGS:-} "$@" | cut -d';' -f1; }

# submit_run DIR ARRAY: the shards ARRAY of the run in DIR, then its merge; records the ids.
submit_run() {
  local dir=$1 array=$2 shards merge
  local -a cmd
  mapfile -t cmd <"$dir/command"
  local env="ALL,FTARM=$FTARM,FTARM_PARTS=$dir/parts,FTARM_OUT=$dir,FTARM_SHARDS=$(cat "$dir/shards")"
  shards=$(submit --array="$array" --export="$env" --output="$dir/logs/shard-%a.out" \
    "$HERE/shard.sbatch" "${cmd[@]}")
  merge=$(submit --dependency="afterok:$shards" --kill-on-invalid-dep=yes \
    --export="$env,FTARM_MERGE_ARGS=$(cat "$dir/merge-args")" --output="$dir/logs/merge.out" \
    "$HERE/merge.sbatch")
  echo "$shards $array $merge" >>"$dir/jobs"
  echo "shards: job $shards (array $array of $(cat "$dir/shards"))"
  echo "merge:  job $merge (after the shards succeed)"
  echo "result: $dir/result.json and $dir/result.txt"
  echo "status: $HERE/status.sh $dir"
}

FTARM=${FTARM:-$(command -v ftarm || true)}
[ -n "$FTARM" ] || die "no ftarm on PATH: set FTARM=/path/to/ftarm"
FTARM=$(realpath "$FTARM")

if [ "${1:-}" = --rerun ]; then
  [ $# = 3 ] || die "usage: submit.sh --rerun DIR I[,J...]"
  dir=$(realpath "$2")
  [ -f "$dir/command" ] || die "$dir is not a run directory of submit.sh"
  for i in ${3//,/ }; do rm -f "$dir/parts/shard-$i.json"; done
  rm -f "$dir/result.json"
  submit_run "$dir" "$3"
  exit 0
fi

[ $# -ge 1 ] || die "usage: submit.sh STUDY ARGS... | submit.sh --rerun DIR I[,J...]"
N=${SHARDS:-4}
[[ "$N" =~ ^[1-9][0-9]*$ ]] || die "SHARDS must be a positive integer, got '$N'"
dir=${FTARM_RUN_DIR:-$PWD/ftarm-run-$1-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$dir/parts" "$dir/logs"
dir=$(realpath "$dir")
printf '%s\n' "$@" >"$dir/command"
echo "$N" >"$dir/shards"
echo "${FTARM_MERGE_ARGS:-}" >"$dir/merge-args"
: >"$dir/jobs"
submit_run "$dir" "0-$((N - 1))"
