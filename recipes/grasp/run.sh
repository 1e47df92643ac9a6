#!/usr/bin/env bash
# The grasp recognizer of Bernardin et al. end to end, run as an HTK user
# would run it, with GraspHTK's tools only:
#
#   GSim -> HCopy (3 feature sets) -> HCompV -> HInit -> HRest -> HERest x8
#        -> HParse -> HVite -> HResults -> GReport
#
# It trains and tests the four single-user systems and the multi-user system
# on the paper's 33-dim features (Tables 2 and 3), and the multi-user system
# on the three feature sets (33, 32, 16 dims; the segmentation study of
# Figs. 7 and 8), then writes an HTML report.
#
# Usage: recipes/grasp/run.sh [options]
#   --quick           few demonstrations and HERest iterations (CI)
#   --out DIR         working and output directory [build/grasp]
#   --seed N          simulator seed [1]
#   --seeds N         run the whole experiment for seeds SEED .. SEED+N-1 (each in
#                     OUT/seedK) and print every table cell as mean +- sd
#   --demos N         demonstrations per user and set [28: 112 + 112 in all]
#   --iterations N    HERest iterations [8]
#   --corpus DIR      use these recordings instead of simulating: DIR/csv/*.csv,
#                     DIR/ref.mlf, DIR/train.scp, DIR/test.scp (file names
#                     start with the user, "u1_...")
#   --features DIR    HCopy configs feat33.cfg feat32.cfg feat16.cfg for
#                     another sensor layout [recipes/grasp]
#   --grammar DIR     grasp.gram, grasp.dict, grasp.hmmlist [grammars]
#   --jobs N          parallel jobs for per-model steps [2]
# Environment: TOOLS = directory of the tools [build/bin].
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
TOOLS=${TOOLS:-$root/build/bin}
out=$root/build/grasp
seed=1 seeds=0 demos=28 iters=8 jobs=2 corpus="" src="" features=$here grammar=$root/grammars
pass=()  # the options each run of --seeds is given

die() { echo "run.sh: $*" >&2; exit 1; }
while [ $# -gt 0 ]; do
  case $1 in
    --quick) demos=7 iters=3 pass+=("$1") ;;
    --out) out=${2:?--out needs a directory}; shift ;;
    --seed) seed=${2:?--seed needs a number}; shift ;;
    --seeds) seeds=${2:?--seeds needs a number}; shift ;;
    --demos) demos=${2:?--demos needs a number}; pass+=("$1" "$2"); shift ;;
    --iterations) iters=${2:?--iterations needs a number}; pass+=("$1" "$2"); shift ;;
    --corpus) corpus=$(cd "${2:?--corpus needs a directory}" && pwd); shift ;;
    --features) features=$(cd "${2:?--features needs a directory}" && pwd); shift ;;
    --grammar) grammar=$(cd "${2:?--grammar needs a directory}" && pwd); shift ;;
    --jobs) jobs=${2:?--jobs needs a number}; pass+=("$1" "$2"); shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown option $1 (try --help)" ;;
  esac
  shift
done

for t in GSim HCopy HCompV HInit HRest HERest HParse HVite HResults GReport; do
  [ -x "$TOOLS/$t" ] || die "$TOOLS/$t not found: build first (./run build) or set TOOLS"
done
for f in grasp.gram grasp.dict grasp.hmmlist; do
  [ -f "$grammar/$f" ] || die "$grammar/$f not found"
done
for s in 33 32 16; do [ -f "$features/feat$s.cfg" ] || die "$features/feat$s.cfg not found"; done

mkdir -p "$out"
out=$(cd "$out" && pwd)

# --seeds N: the experiment once per seed, then each figure as mean +- sd.
if [ "$seeds" -gt 0 ]; then
  [ -z "$corpus" ] || die "--seeds simulates its corpora: not with --corpus"
  dirs=()
  for k in $(seq "$seed" $((seed + seeds - 1))); do
    echo "=== seed $k"
    "$0" "${pass[@]}" --features "$features" --grammar "$grammar" --seed "$k" --out "$out/seed$k" |
      sed -n '/^Table 2/,/^$/p; /^Table 3/,/^$/p'
    dirs+=("$out/seed$k")
  done
  "$here/seeds_summary.sh" "${dirs[@]}"
  exit 0
fi
cd "$out"
mkdir -p logs
export TOOLS out
start=$SECONDS
progress() { printf '[%4ds] %s\n' $((SECONDS - start)) "$*"; }

# Runs one tool, its output in logs/LOG.log; on failure names the step and
# shows the end of its log.
step() {
  local log=$1; shift
  if ! "$TOOLS/$1" "${@:2}" >"logs/$log.log" 2>&1; then
    echo "run.sh: step failed: $*" >&2
    echo "--- end of $out/logs/$log.log:" >&2
    tail -n 15 "logs/$log.log" >&2
    return 1
  fi
}
export -f step

# Runs "step" for each line of stdin (LOG TOOL ARGS...), $jobs at a time;
# the first failure stops xargs from starting more (status 255).
parallel() {
  local rc=0
  xargs -P "$jobs" -L 1 bash -c 'step "$@" || exit 255' _ || rc=$?
  [ "$rc" -eq 0 ] || die "a parallel step failed (messages above)"
}

# --- 1. Recordings -----------------------------------------------------------
if [ -z "$corpus" ]; then
  progress "GSim: simulating 4 users x $demos training and $demos test demonstrations (seed $seed)"
  rm -rf corpus
  step gsim GSim -A -T 1 -s "$seed" -n "$demos" corpus
  corpus=corpus
else
  src=$corpus/  # a given corpus lists its captures relative to itself
fi
ref=$corpus/ref.mlf
users=$(sed 's|.*/||; s|_.*||' "$corpus/train.scp" | sort -u)

# --- 2. Features: HCopy, three feature sets -----------------------------------
for s in 33 32 16; do
  mkdir -p "feat$s"
  sed "s|^[^/].*|$src&|; s|^\(.*/\)\{0,1\}\([^/]*\)\.csv\$|& feat$s/\2.usr|" "$corpus/train.scp" "$corpus/test.scp" >"feat$s/hcopy.scp"
  for set in train test; do
    sed "s|^\(.*/\)\{0,1\}\([^/]*\)\.csv\$|feat$s/\2.usr|" "$corpus/$set.scp" >"feat$s/$set.scp"
    for u in $users; do grep "/${u}_" "feat$s/$set.scp" >"feat$s/${set}_$u.scp" || true; done
  done
done
progress "HCopy: converting $(wc -l <"$corpus/train.scp") + $(wc -l <"$corpus/test.scp") captures to 33, 32 and 16-dim USER features"
for s in 33 32 16; do echo "hcopy$s HCopy -A -T 1 -C $features/feat$s.cfg -S feat$s/hcopy.scp"; done | parallel

# Vector size of a feature set: sampSize in bytes 8-9 of an HTK header.
dims_of() {
  local b
  b=$(od -An -tu1 -j8 -N2 "$(head -n 1 "feat$1/train.scp")")
  set -- $b
  echo $(( ($1 * 256 + $2) / 4 ))
}

# A prototype resized to D dimensions (the proto/ files are 33-dim).
resize_proto() {
  awk -v D="$1" '
    function vec(v,  i, s) { s = ""; for (i = 0; i < D; i++) s = s " " v; return s }
    toupper($1) == "~O" { sub(/<[Ss][Tt][Rr][Ee][Aa][Mm][Ii][Nn][Ff][Oo]> 1 [0-9]+/, "<STREAMINFO> 1 " D)
                          sub(/<[Vv][Ee][Cc][Ss][Ii][Zz][Ee]> [0-9]+/, "<VECSIZE> " D); print; next }
    toupper($1) == "<MEAN>" || toupper($1) == "<VARIANCE>" {
      n = $2; print $1 " " D; left = n; first = ""
      while (left > 0 && (getline line) > 0) { k = split(line, f); if (first == "") first = f[1]; left -= k }
      print vec(first); next }
    { print }' "$2"
}

# Trains one system: NAME FEATSET TRAINSCP; leaves NAME/final/{macros,hmmdefs}.
train_system() {
  local name=$1 s=$2 scp=$3 d D m p i prev
  d=$name D=$(dims_of "$s")
  rm -rf "$d"; mkdir -p "$d/proto" "$d/hmm0" "$d/hmm1" "$d/hmm2"
  for p in lr9 sil3 garb5; do resize_proto "$D" "$here/proto/$p" >"$d/proto/$p"; done
  progress "$name: HCompV (global variance floor, $D dims)"
  step "$d.hcompv" HCompV -A -T 1 -C "$here/config" -f 0.01 -m -S "$scp" -M "$d/hmm0" "$d/proto/lr9"
  { echo "~o <STREAMINFO> 1 $D <VECSIZE> $D <NULLD><USER><DIAGC>"; cat "$d/hmm0/vFloors"; } >"$d/hmm0/macros"
  proto_of() { case $1 in SIL) echo sil3 ;; GARB) echo garb5 ;; *) echo lr9 ;; esac; }
  progress "$name: HInit and HRest ($(wc -l <"$grammar/grasp.hmmlist") models)"
  while read -r m; do
    echo "$d.hinit.$m HInit -A -T 1 -C $here/config -H $d/hmm0/macros -I $ref -l $m -m 1 -o $m -M $d/hmm1 -S $scp $d/proto/$(proto_of "$m")"
  done <"$grammar/grasp.hmmlist" | parallel
  while read -r m; do
    echo "$d.hrest.$m HRest -A -T 1 -C $here/config -H $d/hmm0/macros -I $ref -l $m -m 1 -M $d/hmm2 -S $scp $d/hmm1/$m"
  done <"$grammar/grasp.hmmlist" | parallel
  # One MMF of all models (the ~o header and the floor are in macros).
  while read -r m; do
    awk '/^~[hH]/ { on = 1 } on' "$d/hmm2/$m"
  done <"$grammar/grasp.hmmlist" >"$d/hmm2/hmmdefs"
  cp "$d/hmm0/macros" "$d/hmm2/macros"
  prev=$d/hmm2
  for i in $(seq 1 "$iters"); do
    mkdir -p "$d/herest$i"
    step "$d.herest$i" HERest -A -T 1 -C "$here/config" -I "$ref" -t 250 150 1000 -m 1 -s "$d/herest$i/stats" \
      -S "$scp" -H "$prev/macros" -H "$prev/hmmdefs" -M "$d/herest$i" "$grammar/grasp.hmmlist"
    prev=$d/herest$i
  done
  progress "$name: HERest x$iters: $(grep -h 'average log prob per frame' "logs/$d.herest$iters.log" | tail -n 1 | sed 's/^ *//')"
  rm -rf "$d/final"; cp -r "$prev" "$d/final"
}

# Decodes each user's test list with HVite (in parallel) and scores with
# HResults: NAME/rec_U.mlf, NAME/results_U.txt, NAME/rec.mlf, NAME/results.txt.
test_system() {
  local name=$1 s=$2 u
  progress "$name: HVite and HResults"
  for u in $users; do
    echo "$name.hvite.$u HVite -A -T 1 -C $here/config -H $name/final/macros -H $name/final/hmmdefs -S feat$s/test_$u.scp -i $name/rec_$u.mlf -w grasp.slf $grammar/grasp.dict $grammar/grasp.hmmlist"
  done | parallel
  for u in $users; do
    step "$name.hresults.$u" HResults -A -I "$ref" "$grammar/grasp.hmmlist" "$name/rec_$u.mlf"
    cp "logs/$name.hresults.$u.log" "$name/results_$u.txt"
  done
  { echo "#!MLF!#"; for u in $users; do tail -n +2 "$name/rec_$u.mlf"; done; } >"$name/rec.mlf"
  step "$name.hresults" HResults -A -I "$ref" "$grammar/grasp.hmmlist" "$name/rec.mlf"
  cp "logs/$name.hresults.log" "$name/results.txt"
  step "$name.hresults_conf" HResults -A -p -I "$ref" "$grammar/grasp.hmmlist" "$name/rec.mlf"
  cp "logs/$name.hresults_conf.log" "$name/results_conf.txt"
}

# --- 3. Task network -----------------------------------------------------------
progress "HParse: task grammar to word network"
step hparse HParse -A "$grammar/grasp.gram" grasp.slf

# --- 4. Multi-user systems on the three feature sets ---------------------------
for s in 33 32 16; do
  train_system "multi$s" "$s" "feat$s/train.scp"
  test_system "multi$s" "$s"
done

# N-best lists and word lattices of the multi-user 33-dim system: how much
# a second pass over the 5 best transcriptions could gain (HResults -d 5
# scores the best of them), and lattices for rescoring.
progress "multi33: 5-best lists and word lattices (HVite -n 4 5, -n 4 -z)"
step multi33.nbest HVite -A -T 1 -C "$here/config" -H multi33/final/macros -H multi33/final/hmmdefs \
  -S feat33/test.scp -i multi33/nbest.mlf -n 4 5 -w grasp.slf "$grammar/grasp.dict" "$grammar/grasp.hmmlist"
step multi33.hresults_nbest HResults -A -d 5 -I "$ref" "$grammar/grasp.hmmlist" multi33/nbest.mlf
rm -rf multi33/lattices; mkdir -p multi33/lattices
step multi33.lattices HVite -A -C "$here/config" -H multi33/final/macros -H multi33/final/hmmdefs \
  -S feat33/test.scp -i multi33/lattices/rec.mlf -l multi33/lattices -z lat -n 4 -w grasp.slf \
  "$grammar/grasp.dict" "$grammar/grasp.hmmlist"

# --- 5. Single-user systems (33 dims): trained and tested on one user -----------
for u in $users; do
  train_system "single_$u" 33 "feat33/train_$u.scp"
  # Decoded on the same user's test demonstrations only.
  progress "single_$u: HVite and HResults"
  step "single_$u.hvite" HVite -A -T 1 -C "$here/config" -H "single_$u/final/macros" -H "single_$u/final/hmmdefs" \
    -S "feat33/test_$u.scp" -i "single_$u/rec.mlf" -w grasp.slf "$grammar/grasp.dict" "$grammar/grasp.hmmlist"
  step "single_$u.hresults" HResults -A -I "$ref" "$grammar/grasp.hmmlist" "single_$u/rec.mlf"
  cp "logs/single_$u.hresults.log" "single_$u/results.txt"
done

# --- 6. Tables and report ---------------------------------------------------------
report=()
for u in $users; do report+=(-u "$u" "single_$u/results.txt"); done
for u in $users; do report+=(-m "$u" "multi33/results_$u.txt"); done
report+=(-M multi33/results.txt)
report+=(-s "$(dims_of 33): angles + tactile + max" multi33/rec.mlf multi33/results.txt)
report+=(-s "$(dims_of 32): angles + tactile" multi32/rec.mlf multi32/results.txt)
report+=(-s "$(dims_of 16): angles only" multi16/rec.mlf multi16/results.txt)
report+=(-c multi33/results_conf.txt)
# The first and last test demonstrations of each user, drawn with their
# traces when the 33-feature set is the paper's.
for u in $users; do
  for f in $(sed -n '1p;$p' "feat33/test_$u.scp" | sort -u); do report+=(-f "$(basename "$f" .usr)"); done
done
[ "$(dims_of 33)" -eq 33 ] && report+=(-F feat33)
report+=(-n "multi-user, 33 features, best of 5 (HResults -d 5)" logs/multi33.hresults_nbest.log)
report+=(-l multi33/lattices)
version=$(git -C "$root" describe --always --dirty 2>/dev/null || echo unknown)
if [ -n "$src" ]; then report+=(-i "corpus=$corpus"); else report+=(-i "corpus=simulated by GSim" -i "seed=$seed"); fi
report+=(-i "demonstrations=$(wc -l <"$corpus/train.scp") training, $(wc -l <"$corpus/test.scp") test")
report+=(-i "HERest iterations=$iters" -i "GraspHTK version=$version" -i "tools=$TOOLS")
report+=(-i "date=$(date -u '+%Y-%m-%d %H:%M UTC')")
progress "GReport: tables, figures and the HTML report"
step greport GReport -o report "${report[@]}" "$ref"
cat logs/greport.log
echo
echo "Confusion matrix (multi-user system, 33 dims; rows: reference, columns: recognised):"
sed -n '/Confusion Matrix/,/^=====/p' multi33/results_conf.txt
echo
acc_of() { sed -n 's/^WORD:.*Acc=\([0-9.]*\).*/\1/p' "$1"; }
echo "N-best (multi-user, 33 dims): word accuracy $(acc_of multi33/results.txt) % (1-best)," \
  "$(acc_of logs/multi33.hresults_nbest.log) % (best of 5, HResults -d 5);" \
  "word lattices in $out/multi33/lattices"
echo
progress "done. Report: $out/report/report.html"
