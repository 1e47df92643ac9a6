#!/bin/sh
# One HERest iteration with the training list split over several processes
# on one machine, HTK's way: each shard writes an accumulator file
# (HERest -p N), then one run merges them and updates (HERest -p 0).
# The models are the same bytes as one HERest over the whole list.
#
# usage: herest_sharded.sh -n SHARDS [-P PROCS] -S train.scp -M outdir \
#            [other HERest options] hmmList
#   -n SHARDS  number of pieces the list is cut into (round robin)
#   -P PROCS   processes run at once (default: SHARDS)
#   everything else is passed to every HERest run unchanged (-C -I -H -t
#   -m -u -v -w -s -B -j ...; -s and the model update happen in the merge).
# HERest is taken from $HEREST, else from PATH.
set -eu
HEREST=${HEREST:-HERest}
shards=""; procs=""; scp=""; out=""
pass=""
quote() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/'\\\\''/g")"; }
while [ $# -gt 1 ]; do
  case "$1" in
    -n) shards=$2; shift 2 ;;
    -P) procs=$2; shift 2 ;;
    -S) scp=$2; shift 2 ;;
    -M) out=$2; shift 2 ;;
    *) pass="$pass $(quote "$1")"; shift ;;
  esac
done
[ $# -eq 1 ] || { echo "herest_sharded.sh: HMM list expected last" >&2; exit 2; }
list=$1
[ -n "$shards" ] && [ -n "$scp" ] && [ -n "$out" ] || {
  echo "usage: herest_sharded.sh -n SHARDS [-P PROCS] -S scp -M outdir [HERest options] hmmList" >&2
  exit 2; }
procs=${procs:-$shards}
work="$out/shards"
rm -rf "$work"; mkdir -p "$work"
# Round robin keeps the shards' sizes even whatever the list's order.
awk -v n="$shards" -v dir="$work" 'NF { print > (dir "/list." (NR - 1) % n + 1) }' "$scp"
seq 1 "$shards" | while read -r i; do [ -f "$work/list.$i" ] || : > "$work/list.$i"; done
export HEREST work list
seq 1 "$shards" | xargs -P "$procs" -I{} sh -c \
  "[ -s \"\$work/list.{}\" ] || exit 0; eval \"\$HEREST $pass -p {} -S \\\"\$work/list.{}\\\" -M \\\"\$work\\\" \\\"\$list\\\"\" > \"\$work/log.{}\" 2>&1 || { cat \"\$work/log.{}\" >&2; exit 255; }"
accs=$(for i in $(seq 1 "$shards"); do [ -f "$work/HER$i.acc" ] && printf '%s ' "$work/HER$i.acc"; done)
eval "\"\$HEREST\" $pass -p 0 -M \"\$out\" \"\$list\" $accs"
