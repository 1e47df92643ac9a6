# Sourced by herest_sharded.sh and herest_slurm.sh: their shared options,
# the round-robin split of the training list and the removal of stale
# outputs. The calling script defines usage (prints and exits 2) and
# script_option (returns how many words of "$@" are its own, 0 if none).

die() { echo "$(basename "$0"): $*" >&2; exit 2; }

# Sets shards, scp, out, list and the array herest_args (every other
# option, in order, handed to each HERest run unchanged).
parse_shard_args() {
  shards="" scp="" out="" herest_args=()
  local took
  while [ $# -gt 1 ]; do
    case "$1" in
      -n) shards=$2; shift 2 ;;
      -S) scp=$2; shift 2 ;;
      -M) out=$2; shift 2 ;;
      *) took=0; script_option "$@" || took=$?
         if [ "$took" -gt 0 ]; then shift "$took"; else herest_args+=("$1"); shift; fi ;;
    esac
  done
  [ $# -eq 1 ] && [ -n "$shards" ] && [ -n "$scp" ] && [ -n "$out" ] || usage
  list=$1
  [[ $shards =~ ^[1-9][0-9]*$ ]] || die "-n wants a positive number of shards, not '$shards'"
  [ -r "$scp" ] || die "cannot read the training list $scp"
}

# The work directory $out/shards made afresh (and $out if need be),
# holding list.1 .. list.N.
# Round robin keeps the shards' sizes even whatever the list's order.
split_training_list() {
  work=$out/shards
  rm -rf "$work"
  mkdir -p "$work"
  WORK=$work SHARDS=$shards awk 'BEGIN { n = ENVIRON["SHARDS"]; dir = ENVIRON["WORK"] }
    NF { print > (dir "/list." (NR - 1) % n + 1) }' "$scp"
  local i
  for ((i = 1; i <= shards; ++i)); do [ -f "$work/list.$i" ] || : > "$work/list.$i"; done
}

# Models a previous run wrote to $out (one per -H file) are removed, so a
# failed run cannot look like a result; an -H file that is itself in $out
# (training in place) is kept.
remove_stale_models() {
  local k h
  for ((k = 0; k + 1 < ${#herest_args[@]}; ++k)); do
    [ "${herest_args[k]}" = -H ] || continue
    h=${herest_args[k + 1]}
    if [ -e "$out/$(basename "$h")" ] && ! [ "$out/$(basename "$h")" -ef "$h" ]; then
      rm -f "$out/$(basename "$h")"
    fi
  done
}
