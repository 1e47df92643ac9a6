#!/usr/bin/env bash
# mktree.sh MONOPHONES: the tutorial's tree.hed for this phone set: phone
# class questions, one left and one right question per phone, a TB per
# emitting state of every phone but sil (thresholds for this small corpus:
# RO 20, TB 100 instead of the tutorial's 100 and 350), then AU, CO, ST.
set -euo pipefail
classes=(
  "Stop p b t d k g" "Nasal m n ng" "Fricative f v th s z" "Liquid l r"
  "Glide y w" "Vowel aa ae ah ao ax eh ey ih iy ow uh uw ay" "Affricate jh"
  "Front ae eh ey ih iy" "Back aa ao ow uh uw")
qs() {  # qs NAME PHONES...: a left and a right question
  local name=$1; shift
  local l= r=
  for p in "$@"; do l+="${l:+,}$p-*"; r+="${r:+,}*+$p"; done
  echo "QS \"L_$name\" {$l}"; echo "QS \"R_$name\" {$r}"
}
echo "RO 20.0 stats"; echo "TR 0"
for c in "${classes[@]}"; do qs $c; done
grep -v '^sil$' "$1" | while read -r p; do qs "$p" "$p"; done
echo "TR 2"
for s in 2 3 4; do
  grep -v '^sil$' "$1" | while read -r p; do
    echo "TB 100.0 \"${p}_s$s\" {($p,*-$p,*-$p+*,$p+*).state[$s]}"
  done
done
echo "TR 1"
echo 'AU "fulllist"'; echo 'CO "tiedlist"'; echo 'ST "trees"'
