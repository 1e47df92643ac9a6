#!/bin/bash
# two speakers: spkf (en-us+f3, 150 wpm), spkm (en-gb+m7, 165 wpm)
set -e
P=/work/tmp/tutorial/data/prompts
: > words.mlf.tmp; : > adapt.scp; : > test.scp; : > codetr.scp
echo '#!MLF!#' > words.mlf
mk() { # spk voice speed line kind
  local spk=$1 v=$2 s=$3 n=$4 kind=$5
  local id=$(printf '%s_%02d' $spk $n)
  local words=$(sed -n "${n}p" $P | sed 's/^[0-9]*\. //; s/SENT-START *//; s/ *SENT-END *//')
  local text=$(echo "$words" | tr 'A-Z' 'a-z')
  espeak-ng -v $v -s $s -w wav/$id.raw.wav "$text"
  sox -q wav/$id.raw.wav -r 16000 -b 16 -c 1 wav/$id.wav pad 0.15 0.15; rm wav/$id.raw.wav
  echo "wav/$id.wav mfc/$id.mfc" >> codetr.scp
  echo "mfc/$id.mfc" >> $kind.scp
  { echo "\"*/$id.lab\""; for w in $words; do echo $w; done; echo .; } >> words.mlf
}
for n in 1 2 3 4 5 6 7 8; do mk spkf en-us+f3 150 $n adapt; mk spkm en-gb+m7 165 $((n+8)) adapt; done
for n in 61 62 63 64 65; do mk spkf en-us+f3 150 $n test; mk spkm en-gb+m7 165 $((n+5)) test; done
