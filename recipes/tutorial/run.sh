#!/usr/bin/env bash
# The HTK Book tutorial (chapter 3, "A Tutorial Example of Using HTK") end to
# end on a small synthesised corpus, with whichever HTK-compatible tools are
# first on PATH (real HTK 3.4.1 or GraspHTK: the same script runs both).
#
#   run.sh [--out DIR] [--data DIR] [--make-data DIR] [--ntrain N] [--ntest N]
#
#   --make-data DIR  make the corpus only: HSGen prompts from the tutorial's
#                    grammar, espeak-ng speech (4 voices, 3 speeds), sox to
#                    16 kHz: DIR/{trainprompts,testprompts,wav/*.wav}
#   --data DIR       run the tutorial on a corpus made by --make-data, or on
#                    one holding coded files instead (DIR/mfc/*.mfc, MFCC_0
#                    as the tutorial's HCopy writes them): HCopy is skipped
#   --out DIR        work directory (default tutorial_run)
# Without --data a corpus is made first in OUT/data.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=tutorial_run data= make_only= ntrain=60 ntest=15
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --data) data=$2; shift 2 ;;
    --make-data) make_only=$2; shift 2 ;;
    --ntrain) ntrain=$2; shift 2 ;;
    --ntest) ntest=$2; shift 2 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

step() {  # step NAME TOOL ARGS...: run a tool, its output in logs/NAME.log
  local name=$1; shift
  if ! "$@" > "logs/$name.log" 2>&1; then
    echo "run.sh: step failed: $name ($*)" >&2; tail -5 "logs/$name.log" >&2; exit 1
  fi
}

# ---- the corpus -------------------------------------------------------------
# HSGen's random generator is seeded from the clock (HTK's RandInit(-1)), so
# the prompts are made once here and every later run reads them back.
make_corpus() {  # make_corpus DIR
  local d=$1; mkdir -p "$d/wav" "$d/logs"
  ( cd "$d" && cp "$here/gram" "$here/lexicon" "$here/names" . &&
    HParse gram wdnet && HDMan -m dict lexicon names > logs/hdman.log &&
    HSGen -l -n $((ntrain + ntest)) wdnet dict > prompts &&
    head -n "$ntrain" prompts > trainprompts && tail -n "$ntest" prompts > testprompts )
  local voices=(en-us en-gb en-us+m3 en-us+f2) speeds=(140 160 175) i=0
  for set in train test; do
    while read -r _ words; do
      i=$((i + 1)); local id; id=$(printf '%s%03d' "${set:0:2}" "$i")
      words=$(echo $words | sed 's/SENT-START *//; s/ *SENT-END//')
      local text; text=$(echo "$words" | tr 'A-Z' 'a-z')
      espeak-ng -v "${voices[i % 4]}" -s "${speeds[i % 3]}" -w "$d/wav/$id.raw.wav" "$text"
      sox -q "$d/wav/$id.raw.wav" -r 16000 -b 16 -c 1 "$d/wav/$id.wav" pad 0.15 0.15
      rm "$d/wav/$id.raw.wav"
      echo "$id $words" >> "$d/${set}ids"
    done < "$d/${set}prompts"
  done
}

if [ -n "$make_only" ]; then make_corpus "$make_only"; exit 0; fi
mkdir -p "$out"; out=$(cd "$out" && pwd)
if [ -z "$data" ]; then make_corpus "$out/data"; data=$out/data; fi
data=$(cd "$data" && pwd)
cd "$out"; mkdir -p logs
cp "$here"/{gram,lexicon,names,global.ded,mkphones0.led,mkphones1.led,mktri.led,sil.hed,proto} .

# ---- step 1: the grammar -----------------------------------------------------
step hparse HParse gram wdnet
# ---- step 2: the dictionary (lexicon stands in for BEEP) -----------------------
# The word list: the grammar's words (the lexicon, like BEEP, has more).
grep -o '[A-Z][A-Z-]*' gram | LC_ALL=C sort -u > wlist
step hdman HDMan -m -w wlist -n monophones1 -l dlog dict lexicon names
# HDMan writes an empty output symbol as none: put back the tutorial's "[]"
# so that HVite prints nothing for SENT-START and SENT-END.
sed -i 's/^\(SENT-[A-Z]*\) *sil$/\1  []  sil/' dict
echo 'silence sil' >> dict            # for HVite -b silence in step 8
grep -v '^sp$' monophones1 > monophones0
# ---- step 4: transcriptions --------------------------------------------------
words_mlf() {  # words_mlf IDS: an MLF of the words of each utterance
  awk 'BEGIN { print "#!MLF!#" } { printf "\"*/%s.lab\"\n", $1; for (i = 2; i <= NF; i++) print $i; print "." }' "$1"
}
words_mlf "$data/trainids" > words.mlf
words_mlf "$data/testids" > testref.mlf
step hled0 HLEd -l '*' -d dict -i phones0.mlf mkphones0.led words.mlf
step hled1 HLEd -l '*' -d dict -i phones1.mlf mkphones1.led words.mlf
# ---- step 5: coding the data -------------------------------------------------
mkdir -p mfc
if [ -d "$data/mfc" ]; then
  ln -sf "$data"/mfc/*.mfc mfc/
else
  awk -v d="$data" '{ printf "%s/wav/%s.wav mfc/%s.mfc\n", d, $1, $1 }' "$data/trainids" "$data/testids" > codetr.scp
  step hcopy HCopy -T 1 -C "$here/config.hcopy" -S codetr.scp
fi
awk '{ print "mfc/" $1 ".mfc" }' "$data/trainids" > train.scp
awk '{ print "mfc/" $1 ".mfc" }' "$data/testids" > test.scp
cp "$here/config" config
# ---- step 6: flat start monophones -----------------------------------------
mkdir -p hmm{0..15}
step hcompv HCompV -C config -f 0.01 -m -S train.scp -M hmm0 proto
{ head -3 hmm0/proto; cat hmm0/vFloors; } > hmm0/macros
{ while read -r p; do
    sed -n '/^~h/,$p' hmm0/proto | sed "s/~h \"proto\"/~h \"$p\"/"
  done < monophones0; } > hmm0/hmmdefs
herest() {  # herest FROM TO LIST MLF [EXTRA...]
  local from=$1 to=$2 list=$3 mlf=$4; shift 4
  step "herest_$to" HERest -T 1 -C config -I "$mlf" -t 250.0 150.0 1000.0 "$@" -S train.scp \
    -H "$from/macros" -H "$from/hmmdefs" -M "$to" "$list"
}
herest hmm0 hmm1 monophones0 phones0.mlf
herest hmm1 hmm2 monophones0 phones0.mlf
herest hmm2 hmm3 monophones0 phones0.mlf
# ---- step 7: the silence models ----------------------------------------------
cp hmm3/macros hmm4/macros
{ cat hmm3/hmmdefs
  printf '~h "sp"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n'
  awk '/^~h "sil"/ { s = 1 } s && /^<STATE> 4/ { exit } s && c { print } s && /^<STATE> 3/ { c = 1 }' hmm3/hmmdefs
  printf '<TRANSP> 3\n 0.0 1.0 0.0\n 0.0 0.9 0.1\n 0.0 0.0 0.0\n<ENDHMM>\n'
} > hmm4/hmmdefs
step hhed_sil HHEd -H hmm4/macros -H hmm4/hmmdefs -M hmm5 sil.hed monophones1
herest hmm5 hmm6 monophones1 phones1.mlf
herest hmm6 hmm7 monophones1 phones1.mlf
# ---- step 8: realigning the training data ------------------------------------
step hvite_align HVite -l '*' -o SWT -b silence -C config -a -H hmm7/macros \
  -H hmm7/hmmdefs -i aligned.mlf -m -t 250.0 -y lab -I words.mlf -S train.scp dict monophones1
herest hmm7 hmm8 monophones1 aligned.mlf
herest hmm8 hmm9 monophones1 aligned.mlf
# ---- step 9: triphones from monophones -----------------------------------------
step hled_tri HLEd -n triphones1 -l '*' -i wintri.mlf mktri.led aligned.mlf
{ echo "CL triphones1"
  while read -r p; do echo "TI T_$p {(*-$p+*,$p+*,*-$p).transP}"; done < monophones1
} > mktri.hed
step hhed_cl HHEd -B -H hmm9/macros -H hmm9/hmmdefs -M hmm10 mktri.hed monophones1
herest hmm10 hmm11 triphones1 wintri.mlf -B
herest hmm11 hmm12 triphones1 wintri.mlf -B -s stats
# ---- step 10: tied-state triphones ---------------------------------------------
{ cat global.ded; echo TC; } > global_tri.ded
step hdman_tri HDMan -b sp -n fulllist0 -g global_tri.ded -l flog dict-tri lexicon names
LC_ALL=C sort -u fulllist0 triphones1 > fulllist      # the tutorial's fixfulllist
"$here/mktree.sh" monophones0 > tree.hed
step hhed_tree HHEd -B -H hmm12/macros -H hmm12/hmmdefs -M hmm13 tree.hed triphones1
herest hmm13 hmm14 tiedlist wintri.mlf -B
herest hmm14 hmm15 tiedlist wintri.mlf -B
# ---- step 11: recognising the test data -----------------------------------------
step hvite_test HVite -C config -H hmm15/macros -H hmm15/hmmdefs -S test.scp \
  -l '*' -i recout.mlf -w wdnet -p 0.0 -s 5.0 dict tiedlist
step hresults HResults -I testref.mlf tiedlist recout.mlf
sed -n '/Overall/,$p' logs/hresults.log
