#!/bin/sh
# One HERest iteration over a Slurm cluster: the training list is cut into
# SHARDS pieces, a job array runs `HERest -p N` on each piece (one
# accumulator file per task), and a job that waits for the whole array
# merges them with `HERest -p 0` and writes the new models. Same options
# and same result as herest_sharded.sh (and as one HERest run).
#
# usage: herest_slurm.sh -n SHARDS -S train.scp -M outdir [other HERest options] hmmList
# Environment: HEREST (the HERest binary, default HERest on the nodes'
# PATH), SBATCH_OPTS (extra sbatch options, e.g. "-p short --mem=2G"),
# THREADS (HERest -j per task, default 1; also used as --cpus-per-task).
# Paths must be visible from every node (a shared file system).
set -eu
HEREST=${HEREST:-HERest}
THREADS=${THREADS:-1}
SBATCH_OPTS=${SBATCH_OPTS:-}
shards=""; scp=""; out=""; pass=""
quote() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/'\\\\''/g")"; }
while [ $# -gt 1 ]; do
  case "$1" in
    -n) shards=$2; shift 2 ;;
    -S) scp=$2; shift 2 ;;
    -M) out=$2; shift 2 ;;
    *) pass="$pass $(quote "$1")"; shift ;;
  esac
done
[ $# -eq 1 ] && [ -n "$shards" ] && [ -n "$scp" ] && [ -n "$out" ] || {
  echo "usage: herest_slurm.sh -n SHARDS -S scp -M outdir [HERest options] hmmList" >&2; exit 2; }
list=$1
work="$out/shards"
mkdir -p "$work"
rm -f "$work"/list.* "$work"/HER*.acc
awk -v n="$shards" -v dir="$work" 'NF { print > (dir "/list." (NR - 1) % n + 1) }' "$scp"
for i in $(seq 1 "$shards"); do [ -f "$work/list.$i" ] || : > "$work/list.$i"; done

# Accumulation: task i runs HERest -p i on list.i.
array_id=$(sbatch --parsable $SBATCH_OPTS --array=1-"$shards" --cpus-per-task="$THREADS" \
  --job-name=herest-acc --output="$work/log.%a" --wrap="
    i=\$SLURM_ARRAY_TASK_ID
    [ -s '$work/list.'\$i ] || exit 0
    $HEREST $pass -j $THREADS -p \$i -S '$work/list.'\$i -M '$work' '$list'")

# Merge and update, once every task has succeeded.
sbatch --parsable $SBATCH_OPTS --dependency=afterok:"$array_id" --job-name=herest-merge \
  --output="$out/merge.log" --wrap="
    $HEREST $pass -p 0 -M '$out' '$list' \$(ls '$work'/HER*.acc)"
echo "submitted accumulation array $array_id and its merge job; models will be in $out"
