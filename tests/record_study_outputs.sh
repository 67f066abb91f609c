#!/bin/bash
# The recorded CLI commands of the study layer check: every shardable study run whole,
# with --json/--csv/--plot/--result, in 3 shards, merged (whole, partial, --status, refused
# outputs), and the merge refusals; timing fields masked. Compare two builds with
#   tests/record_study_outputs.sh /abs/old/ftarm /tmp/a; tests/record_study_outputs.sh /abs/new/ftarm /tmp/b
#   diff -r /tmp/a /tmp/b   (BIN must be an absolute path: the script runs in OUTDIR)
# record_study_outputs.sh BIN OUTDIR: runs a fixed set of ftarm commands, writes each one's stdout, stderr,
# exit code and files (timing fields masked) into OUTDIR.
BIN=$1; OUT=$2; rm -rf "$OUT"; mkdir -p "$OUT"; cd "$OUT"
n=0
r() { n=$((n+1)); "$BIN" "$@" > "c$n.out" 2> "c$n.err"; echo "$? $*" > "c$n.rc"; }
WS="workspace --positions 13 --orientations 2 --position-starts 4 --ik-starts 2 --no-timings --threads 2"
SL="slice --resolution 6 --orientations 2 --ik-starts 2 --no-timings"
VO="volume --resolution 6 --orientations 2 --ik-starts 2 --no-timings"
DS="design-search --configs 700 --d7-max 0.2 --starts 3 --refine 2 --max-steps 150 --no-timings"
OP="optimize --starts 9 --refine 4 --max-steps 200 --no-timings"
TR="trajectory --from -0.3 --to 0.3 --step 0.1 --starts 3 --no-timings"
for s in ws sl vo ds op tr; do
  case $s in ws) A=$WS;; sl) A=$SL;; vo) A=$VO;; ds) A=$DS;; op) A=$OP;; tr) A=$TR;; esac
  r $A
  r $A --json --csv $s.csv
  case $s in ws|sl|vo) r $A --result $s.result.json --plot $s.svg;; ds) r $A --csv-k $s.k.csv --plot $s.svg;; tr) r $A --plot $s.svg;; esac
  for i in 0 1 2; do r $A --shard $i/3 --partial $s-$i.json; done
  r merge --no-timings $s-2.json $s-0.json $s-1.json
  r merge --json --no-timings --csv $s.m.csv $s-0.json $s-1.json $s-2.json
  r merge --no-timings --allow-partial $s-0.json $s-2.json
  r merge --no-timings $s-0.json $s-2.json
  r merge --no-timings --csv-k k.csv $s-0.json $s-1.json $s-2.json
  r merge --no-timings --plot p.svg $s-0.json $s-1.json $s-2.json
  r merge --no-timings --result r.json $s-0.json $s-1.json $s-2.json
  mkdir -p st-$s && cp $s-0.json $s-2.json st-$s/
  r merge --no-timings --status st-$s
  r $A --shard 0/3 --partial x.json --json
done
r merge --no-timings ws-0.json sl-1.json
sed 's/"study":"workspace"/"study":"nonesuch"/' ws-0.json > bad-study.json
r merge --no-timings bad-study.json
r merge --no-timings --plot p.svg --result r.json bad-study.json
r merge --no-timings --allow-partial bad-study.json
r merge --no-timings --allow-partial --plot p.svg --result r.json bad-study.json
r merge --no-timings --allow-partial --csv-k k.csv bad-study.json
r trajectory --mode local --shard 0/2 --partial y.json
r design-search --configs 700 --d7-max 0.2 --shard 0/2 --partial z.json --csv-k k.csv
# mask timings in partial files
for f in *.json st-*/*.json; do sed -i -E 's/"seconds":[0-9.e+-]+/"seconds":0/; s/"part_seconds":\[[^]]*\]/"part_seconds":[]/' "$f"; done
sed -i -E 's/\([0-9.]+ s\)/(T s)/' *.err
sed -i -E 's/shard time: .*/shard time: T/' *.out
