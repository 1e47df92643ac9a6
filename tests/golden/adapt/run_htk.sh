#!/bin/bash
# HTK 3.4.1 runs for tests/golden/adapt (run in /work/tmp/adapt with HTK on PATH)
set -e
G=golden; rm -rf $G; mkdir -p $G/out
H="-H hmm7b/macros -H hmm7b/hmmdefs"
M='*/%%%%_*.mfc'
run() { local name=$1; shift; set +e; "$@" > $G/out/$name.log 2>&1; echo $? > $G/out/$name.rc; set -e; }
for k in mllr cmllr; do
  cfgk=config.global; [ $k = cmllr ] && cfgk=config.cmllr
  mkdir -p $G/out/$k
  run herest_$k HERest -T 1 -C config -C $cfgk -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/$k $k -J classes -h "$M" monophones1
  run hvite_$k HVite -k -J $G/out/$k $k -J classes -h "$M" -C config $H -S test.scp -l '*' -i $G/out/recout_$k.mlf -w wdnet -p 0.0 -s 5.0 dict monophones1
done
run hvite_si HVite -C config $H -S test.scp -l '*' -i $G/out/recout_si.mlf -w wdnet -p 0.0 -s 5.0 dict monophones1
for k in MLLRMEAN CMLLR; do mkdir -p $G/out/tree_$k
  run herest_tree_$k HERest -T 1 -C config -C config.tree.$k -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/tree_$k tree -J classes -h "$M" monophones1
done
mkdir -p $G/out/tree1000
run herest_tree1000 HERest -T 1 -C config -C config.tree1000 -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/tree1000 tree -J classes -h "$M" monophones1
mkdir -p $G/out/tmf
run herest_tmf HERest -C config -C config.tmf -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/tmf mllr -J classes -h "$M" -z all.tmf monophones1
mkdir -p $G/out/bin
run herest_bin HERest -C config -C config.cmllr -C config.bin -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/bin cmllr -J classes -h "$M" monophones1
# errors
mkdir -p $G/out/err
run err_nomask HERest -C config -C config.global -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/err x -J classes -h '*/%%%%%%%%%%%%%%%%%%%%%%.mfc' monophones1
run err_nobase HERest -C config -C config.global -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/err x -h "$M" monophones1
run err_mixed HERest -C config -C config.global -S adapt.scp -I adaptPhones.mlf $H -u am -K $G/out/err x -J classes -h "$M" monophones1
run err_lastJ HERest -C config -C config.global -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/err x -h "$M" -J classes monophones1
run err_hvite_mask HVite -k -J $G/out/mllr mllr -J classes -h '*/%%%%%%%%%%%%%%%%.mfc' -C config $H -S test.scp -l '*' -i x.mlf -w wdnet -p 0.0 -s 5.0 dict monophones1
run err_hvite_noxform HVite -k -J classes -h "$M" -C config $H -S test.scp -l '*' -i x.mlf -w wdnet -p 0.0 -s 5.0 dict monophones1
mkdir -p $G/out/tmf_savebase
run herest_tmf_savebase HERest -C config -C config.tmf -C config.savebase -S adapt.scp -I adaptPhones.mlf $H -u a -K $G/out/tmf_savebase mllr -J classes -h "$M" -z all.tmf monophones1
# -a: the transforms above as input transforms, a new MLLRMEAN one estimated on top
mkdir -p $G/out/in_mllr $G/out/in_cmllr
run herest_in_mllr HERest -T 1 -C config -C config.tree1000 -S adapt.scp -I adaptPhones.mlf $H -u a -a -J $G/out/mllr mllr -K $G/out/in_mllr mllr2 -J classes -h "$M" monophones1
run herest_in_cmllr HERest -T 1 -C config -C config.global -S adapt.scp -I adaptPhones.mlf $H -u a -a -J $G/out/cmllr cmllr -K $G/out/in_cmllr mllr2 -J classes -h "$M" monophones1
run hvite_cmllr_t1 HVite -T 1 -k -J $G/out/cmllr cmllr -J classes -h "$M" -C config $H -S test.scp -l '*' -i x.mlf -w wdnet -p 0.0 -s 5.0 dict monophones1
