#!/usr/bin/env bash
# The tables of several runs of run.sh (one per seed) as mean +- sd of each
# figure beside the paper's: seeds_summary.sh RUNDIR...
set -euo pipefail
[ $# -gt 0 ] || { echo "usage: seeds_summary.sh RUNDIR..." >&2; exit 1; }

acc_of() { sed -n 's/^WORD:.*Acc=\([0-9.-]*\).*/\1/p' "$1"; }

# Prints "name mean sd paper" from lines "value" on stdin.
stats() {
  awk -v name="$1" -v paper="$2" -v unit="$3" '
    { x[NR] = $1; s += $1 }
    END { m = s / NR; for (i = 1; i <= NR; i++) v += (x[i] - m) ^ 2
          sd = NR > 1 ? sqrt(v / (NR - 1)) : 0
          line = sprintf("  %-30s %8.2f +- %5.2f%s", name, m, sd, unit)
          if (paper != "") line = line sprintf("   paper %5.1f%s   diff %+6.2f", paper, unit, m - paper)
          print line }'
}

echo
echo "Mean +- sd over $# seeds ($(for d in "$@"; do basename "$d"; done | tr '\n' ' '))"
echo "Table 2: single-user systems, word accuracy (%)"
paper2=(92.2 88.7 85.7 76.8) paper3=(91.1 89.9 90.5 92.2)
for i in 1 2 3 4; do
  for d in "$@"; do acc_of "$d/single_u$i/results.txt"; done | stats "u$i" "${paper2[$((i - 1))]}" ""
done
echo "Table 3: multi-user system, word accuracy (%)"
for i in 1 2 3 4; do
  for d in "$@"; do acc_of "$d/multi33/results_u$i.txt"; done | stats "u$i" "${paper3[$((i - 1))]}" ""
done
for d in "$@"; do acc_of "$d/multi33/results.txt"; done | stats total 90.9 ""
echo "Segmentation study (multi-user): see the per-seed tables for the definitions"
# Segmentation rows of GReport's table: name (28 columns), word acc, frame
# acc, start mean, start |.|, ms, end mean, end |.|, ms, separated, gap GARB.
cols=("word acc %:1" "frame acc %:2" "start mean ms:3" "start |.| ms:4" "end mean ms:6"
      "end |.| ms:7" "separated %:9" "gap GARB %:10")
for set in "33:" "32:" "16:"; do
  for c in "${cols[@]}"; do
    for d in "$@"; do
      sed -n '/^Segmentation study/,/^  (/p' "$d/logs/greport.log" | grep "^  $set" |
        cut -c31- | tr -d '%' | awk -v k="${c##*:}" '{ print $k }'
    done | stats "$set ${c%:*}" "" ""
  done
done
