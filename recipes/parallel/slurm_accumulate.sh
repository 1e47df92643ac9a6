#!/usr/bin/env bash
# One task of herest_slurm.sh's job array: HERest -p i over list.i, its
# output in log.i. A failed task leaves failed.i (its exit status) and
# cancels the rest of the array, so the merge job ends at once.
# args: HEREST WORKDIR HMMLIST THREADS [HERest options...]
herest=$1 work=$2 list=$3 threads=$4
shift 4
i=$SLURM_ARRAY_TASK_ID
exec > "$work/log.$i" 2>&1
[ -s "$work/list.$i" ] || exit 0
"$herest" "$@" -N "$threads" -p "$i" -S "$work/list.$i" -M "$work" "$list" && exit 0
status=$?
echo "$status" > "$work/failed.$i"
scancel "$SLURM_ARRAY_JOB_ID"
exit "$status"
