#!/usr/bin/env bash
# Shard-overhead benchmark (not a test): runs one study whole and as N shards one after the
# other on the same machine, and reports the single run's wall time, the per-unit cost, the sum
# of the shards' times (from their partial files) ÷ the single run's time, and the merge's time.
#
#   bench/shard_overhead.sh [N] [STUDY ARGS...]
#   default: 4 shards of `workspace --positions 3000 --orientations 8 --position-starts 512
#            --ik-starts 6 --seed 11` (Table IV at the docs' precision: several minutes)
# FTARM (default target/release/ftarm, built if missing), THREADS (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
N=${1:-4}
shift || true
ARGS=("$@")
[ ${#ARGS[@]} -gt 0 ] || ARGS=(workspace --positions 3000 --orientations 8 --position-starts 512 --ik-starts 6 --seed 11)
FTARM=${FTARM:-target/release/ftarm}
[ -x "$FTARM" ] || cargo build --release -p ftarm-cli --quiet
THREADS=${THREADS:-2}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
now() { date +%s.%N; }
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); ftarm ${ARGS[*]} --threads $THREADS"
t0=$(now)
/usr/bin/time -f "%U %S" -o "$W/cpu" "$FTARM" "${ARGS[@]}" --threads "$THREADS" --json >"$W/single.json"
t1=$(now)
single=$(echo "$t1 - $t0" | bc -l)
for ((i = 0; i < N; i++)); do
  "$FTARM" "${ARGS[@]}" --threads "$THREADS" --shard "$i/$N" --partial "$W/p$i.json" 2>/dev/null
done
t2=$(now)
"$FTARM" merge --json "$W"/p*.json >"$W/merged.json"
t3=$(now)
python3 - "$W" "$N" "$single" "$(echo "$t3 - $t2" | bc -l)" <<'PY'
import json, sys, glob
w, n, single, merge = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
cpu = sum(map(float, open(w + "/cpu").read().split()))
parts = [json.load(open(p)) for p in sorted(glob.glob(w + "/p*.json"))]
units = parts[0]["units"]
shard_sum = sum(p["seconds"] for p in parts)
strip = lambda d: {k: v for k, v in d.items() if "seconds" not in k}
same = strip(json.load(open(w + "/single.json"))) == strip(json.load(open(w + "/merged.json")))
print(f"| single run wall | {single:.2f} s | {units} units, {single / units * 1e3:.2f} ms wall per unit |")
print(f"| single run CPU (user + sys) | {cpu:.2f} s | {cpu / units * 1e3:.2f} ms CPU per unit |")
print(f"| {n} shards, sum of shard times | {shard_sum:.2f} s | overhead ratio {shard_sum / single:.3f} |")
print(f"| longest shard | {max(p['seconds'] for p in parts):.2f} s | |")
print(f"| merge (process start to JSON) | {merge:.3f} s | |")
print(f"| merged = single (seconds aside) | {same} | |")
PY
