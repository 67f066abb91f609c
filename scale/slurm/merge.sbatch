#!/bin/bash
# The merge of a sharded ftarm study (submitted by submit.sh with --dependency=afterok on the
# shards' array): `ftarm merge` of every partial file in $FTARM_PARTS, the JSON summary into
# $FTARM_OUT/result.json and the text report into $FTARM_OUT/result.txt. Extra merge options
# (--csv FILE, --plot FILE, --no-timings) come from $FTARM_MERGE_ARGS. ftarm merge refuses
# (exit 2, naming the shard) when a shard is missing, duplicated, truncated or of another run.
#SBATCH --job-name=ftarm-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${FTARM_PARTS:?}" "${FTARM_OUT:?}"
FTARM=${FTARM:-ftarm}
shopt -s nullglob
parts=("$FTARM_PARTS"/shard-*.json)
if [ ${#parts[@]} = 0 ]; then
  echo "error: merge: no partial files in $FTARM_PARTS" >&2
  exit 2
fi
# shellcheck disable=SC2086  # FTARM_MERGE_ARGS is a list of options
"$FTARM" merge ${FTARM_MERGE_ARGS:-} --json "${parts[@]}" >"$FTARM_OUT/result.json.tmp"
mv "$FTARM_OUT/result.json.tmp" "$FTARM_OUT/result.json"
# shellcheck disable=SC2086
"$FTARM" merge ${FTARM_MERGE_ARGS:-} "${parts[@]}" >"$FTARM_OUT/result.txt"
echo "merged ${#parts[@]} shards into $FTARM_OUT/result.json"
