#!/usr/bin/env bash
# One HERest iteration over a Slurm cluster: the training list is cut into
# SHARDS pieces, a job array runs `HERest -p N` on each piece (one
# accumulator file per task, slurm_accumulate.sh), and a job that waits
# for the whole array merges them with `HERest -p 0` and writes the new
# models (slurm_merge.sh). Same options and same result as
# herest_sharded.sh (and as one HERest run). A failed task cancels the
# rest of the array, and the merge job is then cancelled
# (--kill-on-invalid-dep), never left pending.
#
# usage: herest_slurm.sh -n SHARDS -S train.scp -M outdir [--wait] \
#            [other HERest options] hmmList
#   --wait  block until the merge job ends and exit with its status; on
#           failure name the failed shards and the logs to read.
# Environment: HEREST (the HERest binary, default HERest on the nodes'
# PATH), SBATCH_OPTS (extra sbatch options, split at white space, e.g.
# "-p short --mem=2G"), THREADS (HERest -N per task, default 1; also
# --cpus-per-task). Paths must be visible from every node (a shared file
# system); any characters in them are safe.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/shard_lib.sh"
HEREST=${HEREST:-HERest}
THREADS=${THREADS:-1}
read -ra sbatch_opts <<< "${SBATCH_OPTS:-}"
wait_for_merge=0
usage() {
  echo "usage: herest_slurm.sh -n SHARDS -S scp -M outdir [--wait] [HERest options] hmmList" >&2
  exit 2
}
script_option() { [ "$1" = --wait ] && { wait_for_merge=1; return 1; }; return 0; }
parse_shard_args "$@"
[[ $THREADS =~ ^[1-9][0-9]*$ ]] || die "THREADS wants a positive number, not '$THREADS'"
# Array indices run 1..SHARDS and must stay below the cluster's MaxArraySize.
max_array=$(scontrol show config 2>/dev/null | awk '$1 == "MaxArraySize" { print $3 }')
max_array=${max_array:-1001}
[ "$shards" -lt "$max_array" ] || die "-n $shards: this cluster's MaxArraySize is $max_array (at most $((max_array - 1)) shards)"
split_training_list
remove_stale_models
rm -f "$out/merge.log"

# The logs are written by the task scripts, not by Slurm, whose --output
# would read '%' in a path as a pattern.
array_id=$(sbatch --parsable "${sbatch_opts[@]}" --array=1-"$shards" --cpus-per-task="$THREADS" \
  --job-name=herest-acc --output=/dev/null \
  "$here/slurm_accumulate.sh" "$HEREST" "$work" "$list" "$THREADS" "${herest_args[@]}")
array_id=${array_id%%;*}
merge_id=$(sbatch --parsable "${sbatch_opts[@]}" --dependency=afterok:"$array_id" \
  --kill-on-invalid-dep=yes --job-name=herest-merge --output=/dev/null \
  "$here/slurm_merge.sh" "$HEREST" "$work" "$out" "$list" "$shards" "${herest_args[@]}")
merge_id=${merge_id%%;*}
echo "submitted accumulation array $array_id (logs $work/log.N) and merge job $merge_id" \
     "(log $out/merge.log); models will be in $out"
[ "$wait_for_merge" -eq 1 ] || exit 0

while [ -n "$(squeue -h -j "$merge_id" -o %T 2>/dev/null)" ]; do sleep 1; done
status=$(cat "$work/merge.status" 2>/dev/null || echo 1)
if [ "$status" -eq 0 ]; then
  echo "merge job $merge_id done: models in $out"
  exit 0
fi
for f in "$work"/failed.*; do
  [ -e "$f" ] && echo "herest_slurm.sh: shard ${f##*.} failed (exit $(cat "$f")): see $work/log.${f##*.}" >&2
done
if [ -f "$work/merge.status" ]; then
  echo "herest_slurm.sh: merge job $merge_id failed (exit $status): see $out/merge.log" >&2
else
  echo "herest_slurm.sh: merge job $merge_id did not run: a shard failed" >&2
fi
exit "$status"
