#!/usr/bin/env bash
# One HERest iteration with the training list split over several processes
# on one machine, HTK's way: each shard writes an accumulator file
# (HERest -p N), then one run merges them and updates (HERest -p 0).
# The models are the same bytes as one HERest over the whole list. When a
# shard fails, the shards still running are stopped and its log is shown.
#
# usage: herest_sharded.sh -n SHARDS [-P PROCS] -S train.scp -M outdir \
#            [other HERest options] hmmList
#   -n SHARDS  number of pieces the list is cut into (round robin)
#   -P PROCS   processes run at once (default: SHARDS)
#   everything else is passed to every HERest run unchanged (-C -I -H -t
#   -m -u -v -w -s -B -N ...; -s and the model update happen in the merge).
# HERest is taken from $HEREST, else from PATH.
set -euo pipefail
source "$(dirname "$0")/shard_lib.sh"
HEREST=${HEREST:-HERest}
procs=""
usage() {
  echo "usage: herest_sharded.sh -n SHARDS [-P PROCS] -S scp -M outdir [HERest options] hmmList" >&2
  exit 2
}
script_option() { [ "$1" = -P ] && { procs=$2; return 2; }; return 0; }
parse_shard_args "$@"
procs=${procs:-$shards}
[[ $procs =~ ^[1-9][0-9]*$ ]] || die "-P wants a positive number of processes, not '$procs'"
split_training_list
remove_stale_models

declare -A running=()  # pid -> shard
stop_shards() {
  [ ${#running[@]} -gt 0 ] || return 0
  kill "${!running[@]}" 2>/dev/null || true
  wait "${!running[@]}" 2>/dev/null || true
  running=()
}
trap 'stop_shards; exit 143' TERM INT HUP

# Waits for one shard; a failure stops the others and ends the run.
reap_one() {
  local pid status=0
  wait -n -p pid "${!running[@]}" || status=$?
  local i=${running[$pid]}
  unset "running[$pid]"
  if [ "$status" -ne 0 ]; then
    stop_shards
    echo "herest_sharded.sh: shard $i failed (exit $status; log $work/log.$i), the other shards were stopped" >&2
    cat "$work/log.$i" >&2
    exit "$status"
  fi
}

for ((i = 1; i <= shards; ++i)); do
  [ -s "$work/list.$i" ] || continue
  while [ ${#running[@]} -ge "$procs" ]; do reap_one; done
  "$HEREST" "${herest_args[@]}" -p "$i" -S "$work/list.$i" -M "$work" "$list" > "$work/log.$i" 2>&1 &
  running[$!]=$i
done
while [ ${#running[@]} -gt 0 ]; do reap_one; done

accs=()
for ((i = 1; i <= shards; ++i)); do [ -f "$work/HER$i.acc" ] && accs+=("$work/HER$i.acc"); done
exec "$HEREST" "${herest_args[@]}" -p 0 -M "$out" "$list" "${accs[@]}"
