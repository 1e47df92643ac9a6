// HHEd against HTK 3.4.1: the recipe's merge of single-model files into
// one MMF (byte-identical to the golden hmm0/hmmdefs), and a script using
// every supported command (TI UT AT RT SH CO MU RN) on the golden hmm10
// models, checked against HTK 3.4.1's trace output and values from the MMF
// HTK wrote for the same script.
#include <gtest/gtest.h>

#include <sstream>

#include "htkio/base/files.h"
#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

const char* kScript = R"(TI "sil_st" {SIL.state[2-4]}
TI "tr_grasp" {(Po*,T*).transP}
TI "meanA" {PE.state[2].mix[1].mean,Add.state[2].mix[1].mean}
TI varB {(PE,Add,CMF).state[3].mix[1].cov}
AT 2 4 0.1 {PoS.transP}
RT 1 3 {GARB.transP}
SH
UT {PoH.transP}
UT {SIL.state[3]}
CO "newlist"
MU +2 {GARB.state[2-3].mix}
MU 3 {REL.state[5].stream[1].mix}
RN "newid"
)";

// HTK 3.4.1 output: `HHEd -T 7 -H hmm10/hmmdefs -M out script models.lst`.
const char* kHtkLog = R"(HHEd
 17/17 Models Loaded [11 states max, 1 mixes max]

TI sil_st {}
 Tie items
   Macro: ~s:sil_st created for 3/3 items

TI tr_grasp {}
 Tie items
   Macro: ~t:tr_grasp created for 9/9 items

TI meanA {}
 Tie items
   Macro: ~u:meanA created for 2/2 items

TI varB {}
 Tie items
   Macro: ~v:varB created for 3/3 items

AT 2 4 0.100 {}
 Adding transitions to transP
 AT: 1 transP matrices adjusted

RT 1 3 {}
 Removing transitions from transP
 RT: 1 transP matrices adjusted
Summary of Current HMM Set

1.Name: PE
  State 2: 
    Stream 1: 
      Mix 1:  ~u:meanA
  State 3: 
    Stream 1: 
      Mix 1:  ~v:varB
2.Name: Add
  State 2: 
    Stream 1: 
      Mix 1:  ~u:meanA
  State 3: 
    Stream 1: 
      Mix 1:  ~v:varB
3.Name: CMF ~v:varB
4.Name: Lat
5.Name: PMF
6.Name: PoD
   TransP:  ~t:tr_grasp
7.Name: PoE
   TransP:  ~t:tr_grasp
8.Name: PoH
   TransP:  ~t:tr_grasp
9.Name: PoI
   TransP:  ~t:tr_grasp
10.Name: PoS
   TransP:  ~t:tr_grasp
11.Name: REL
12.Name: SIL
  State 2:  ~s:sil_st
  State 3:  ~s:sil_st
  State 4:  ~s:sil_st
13.Name: TVI
   TransP:  ~t:tr_grasp
14.Name: Tip
   TransP:  ~t:tr_grasp
15.Name: Tpd
   TransP:  ~t:tr_grasp
16.Name: TVII
   TransP:  ~t:tr_grasp
17.Name: GARB
------------

UT {}
 Untie previously tied structures
 UT: Untied 1 ~t structures

UT {}
 Untie previously tied structures
 UT: Untied 1 ~s structures

CO newlist
 Create compact HMMList
            PE ++
           Add ++
           CMF ++
           Lat ++
           PMF ++
           PoD ++
           PoE ++
           PoH ++
           PoI ++
           PoS ++
           REL ++
           SIL ++
           TVI ++
           Tip ++
           Tpd ++
          TVII ++
          GARB ++
 CO: HMMs 17 Logical 17 Physical

MU +2 {}
 Mixup by 2 components per stream
  Mean GC = -167.466461, Std Dev GC = 19.056452
          GARB : mixup 1 -> 3
               : Split 1 (weight=1.000, count=0, score=1.000)
               : Split 1 (weight=0.500, count=1, score=-0.500)
          GARB : mixup 1 -> 3
               : Split 1 (weight=1.000, count=0, score=1.000)
               : Split 1 (weight=0.500, count=1, score=-0.500)
 MU: Number of mixes increased from 2 to 6

MU 3 {}
 Mixup to 3 components per stream
  Mean GC = -167.180450, Std Dev GC = 18.969120
           REL : mixup 1 -> 3
               : Split 1 (weight=1.000, count=0, score=1.000)
               : Split 1 (weight=0.500, count=1, score=-0.500)
 MU: Number of mixes increased from 1 to 3

Saving new HMM files ...
Edit Complete
)";

}  // namespace

TEST(HHEdGolden, MergesFlatModelsIntoGoldenHmm0) {
  TempDir d;
  setup_recipe_dir(d);
  // hmm0/flat as the recipe made it: each model a renamed copy of its
  // HCompV prototype.
  run("mkdir flat", d.path());
  std::istringstream list(slurp(d / "models.lst"));
  std::string m;
  while (list >> m) {
    const std::string p = m == "SIL" ? "sil3" : m == "GARB" ? "garb5" : "lr9";
    std::string text = slurp(golden("htk/hmm0/" + p));
    const std::string from = "~h \"" + p + "\"";
    text.replace(text.find(from), from.size(), "~h \"" + m + "\"");
    spit(d / ("flat/" + m), text);
  }
  ASSERT_TRUE(file_exists(d / "flat/PoS"));
  RunResult r = run(tool("HHEd") + " -A -C config -H " + golden("htk/hmm0/macros") +
                        " -d flat -w merged " + golden("htk/empty.hed") + " models.lst",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(slurp(d / "merged"), slurp(golden("htk/hmm0/hmmdefs")));
}

TEST(HHEdGolden, CommandsMatchHtk) {
  TempDir d;
  setup_recipe_dir(d);
  spit(d / "edit.hed", kScript);
  run("mkdir out", d.path());
  RunResult r = run(tool("HHEd") + " -T 7 -H " + golden("htk/hmm10/hmmdefs") +
                        " -M out edit.hed models.lst",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, kHtkLog);
  // CO wrote the list (nothing was identical), in HTK's table order
  // (HTK 3.4.1 output).
  EXPECT_EQ(slurp(d / "newlist"),
            "PE\nAdd\nCMF\nLat\nPMF\nPoD\nPoE\nPoH\nPoI\nPoS\nREL\nSIL\nTVI\nTip\nTpd\nTVII\nGARB\n");
  HmmSet hs = load_mmf(d / "out/hmmdefs", d / "models.lst");
  // TI/UT: SIL states 2 and 4 share ~s "sil_st", state 3 is its own copy.
  HmmDef* sil = hs.find_physical("SIL");
  ASSERT_NE(sil, nullptr);
  EXPECT_EQ(sil->states[1]->macro, "sil_st");
  EXPECT_EQ(sil->states[1], sil->states[3]);
  EXPECT_NE(sil->states[2], sil->states[1]);
  EXPECT_NEAR(sil->states[1]->streams[0].mix[0].pdf->gconst, -1.765199e+02, 1e-3);
  // Tied transitions (PoH untied), then AT 2 4 0.1 on the shared matrix
  // (HTK's row: 0 7.680261e-01 1.319738e-01 9.999999e-02 0 ...).
  HmmDef* pos = hs.find_physical("PoS");
  EXPECT_EQ(pos->trans->macro, "tr_grasp");
  EXPECT_EQ(pos->trans, hs.find_physical("TVII")->trans);
  EXPECT_TRUE(hs.find_physical("PoH")->trans->macro.empty());
  EXPECT_NEAR(pos->trans->prob(1, 1), 7.680261e-01, 1e-6);
  EXPECT_NEAR(pos->trans->prob(1, 2), 1.319738e-01, 1e-6);
  EXPECT_NEAR(pos->trans->prob(1, 3), 9.999999e-02, 1e-6);
  // Tied mean and variance macros.
  EXPECT_EQ(hs.find_physical("PE")->states[1]->streams[0].mix[0].pdf->mean,
            hs.find_physical("Add")->states[1]->streams[0].mix[0].pdf->mean);
  EXPECT_NEAR(hs.find_physical("PE")->states[1]->streams[0].mix[0].pdf->mean->v[0], 4.738895e-01, 1e-6);
  EXPECT_EQ(hs.find_physical("CMF")->states[2]->streams[0].mix[0].pdf->var->macro, "varB");
  // MU +2 on GARB states 2-3: HTK's split of the heaviest component.
  const StreamElem& g = hs.find_physical("GARB")->states[1]->streams[0];
  ASSERT_EQ(g.num_mix(), 3);
  EXPECT_FLOAT_EQ(g.mix[0].weight, 0.25f);
  EXPECT_FLOAT_EQ(g.mix[1].weight, 0.5f);
  EXPECT_FLOAT_EQ(g.mix[2].weight, 0.25f);
  const double m1[] = {6.018242e-01, 5.056405e-01, 5.226290e-01, 3.165415e-01};
  const double m2[] = {5.388340e-01, 2.850590e-01, 4.337251e-01, 2.728807e-01};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(g.mix[0].pdf->mean->v[k], m1[k], 1e-6);
    EXPECT_NEAR(g.mix[1].pdf->mean->v[k], m2[k], 1e-6);
  }
  EXPECT_NEAR(g.mix[0].pdf->gconst, -1.453673e+02, 1e-3);
  EXPECT_EQ(hs.find_physical("REL")->states[4]->streams[0].num_mix(), 3);
  EXPECT_EQ(hs.opts.hmm_set_id, "newid");
}

TEST(HHEdErrors, UnknownCommandAndBadItemList) {
  TempDir d;
  setup_recipe_dir(d);
  spit(d / "bad.hed", "XX {SIL.transP}\n");
  RunResult r = run(tool("HHEd") + " -H " + golden("htk/hmm10/hmmdefs") + " -M . bad.hed models.lst",
                    d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+2650]  DoEdit: Command XX not recognised"), std::string::npos) << r.err;
  spit(d / "bad2.hed", "TI x {SIL.state[2}\n");
  r = run(tool("HHEd") + " -H " + golden("htk/hmm10/hmmdefs") + " -M . bad2.hed models.lst",
          d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7230]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("] expected"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(d / "hmmdefs"));
  spit(d / "bad3.hed", "MU 2 {SIL.state[2].mix[1]}\n");
  r = run(tool("HHEd") + " -H " + golden("htk/hmm10/hmmdefs") + " -M . bad3.hed models.lst",
          d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7231]  ChkType: Attempt to form list from different types m and p"),
            std::string::npos)
      << r.err;
}
