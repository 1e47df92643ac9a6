#!/usr/bin/env bash
# herest_slurm.sh's merge job: HERest -p 0 over every shard's accumulator
# file, output in OUTDIR/merge.log, exit status in WORKDIR/merge.status.
# args: HEREST WORKDIR OUTDIR HMMLIST SHARDS [HERest options...]
herest=$1 work=$2 out=$3 list=$4 shards=$5
shift 5
exec > "$out/merge.log" 2>&1
set -- "$@" -p 0 -M "$out" "$list"
for ((i = 1; i <= shards; ++i)); do [ -f "$work/HER$i.acc" ] && set -- "$@" "$work/HER$i.acc"; done
"$herest" "$@"
status=$?
echo "$status" > "$work/merge.status"
exit "$status"
