// MMF features beyond the grasp recipe: tying by macros, two streams,
// mixtures with missing components, full covariance, several -H files.
// Expected outputs are HTK 3.4.1 HHEd's (tests/golden/mmf/README).
#include <gtest/gtest.h>

#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/model/likelihood.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::slurp;

namespace {

std::string data(const std::string& f) { return ghtk::test::source("tests/golden/mmf/" + f); }

// HHEd with an empty edit script: load, refresh gConsts, save into dir.
void hhed(const std::vector<std::string>& mmfs, const std::string& list, const std::string& dir, bool binary) {
  MmfConfig cfg;
  HmmSet hs = load_hmm_set(mmfs, list, cfg);
  fix_all_gconsts(hs);
  save_hmm_set(hs, dir, "", "", binary, cfg);
}

TEST(MmfTied, SharedStructuresAreOneObject) {
  HmmSet hs = load_hmm_set({data("tied.mmf")}, data("tied.list"), MmfConfig{});
  HmmDef* a = hs.find_physical("a");
  HmmDef* b = hs.find_physical("b");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(hs.find_logical("c"), b);  // "c b" in the list
  EXPECT_EQ(b->nuse, 2);
  EXPECT_EQ(a->states[1], b->states[1]);
  EXPECT_EQ(a->states[1]->macro, "shared");
  EXPECT_EQ(hs.kind, HSetKind::Shared);
  EXPECT_EQ(a->trans->macro, "tr3");
  const StateInfo& s3 = *b->states[2];
  ASSERT_EQ(s3.streams.size(), 2u);
  ASSERT_EQ(s3.streams[0].num_mix(), 3);
  EXPECT_EQ(s3.streams[0].mix[1].weight, 0.0f);  // not in the file: empty component
  EXPECT_EQ(s3.streams[0].mix[0].pdf, a->states[1]->streams[0].mix[0].pdf);  // ~m "g1"
  EXPECT_EQ(s3.streams[0].mix[0].pdf->var->macro, "var1");
  ASSERT_TRUE(s3.weights);  // two streams without <SWeights>: all 1
  EXPECT_EQ(s3.weights->v, (std::vector<float>{1.0f, 1.0f}));
  EXPECT_EQ(hs.opts.parm_kind, ParmKind(MFCC | HASENERGY | HASDELTA));
  EXPECT_EQ(hs.opts.swidth, (std::vector<int>{3, 1}));
  EXPECT_NEAR(a->trans->prob(1, 2), 0.3, 1e-7);
  EXPECT_EQ(a->trans->log_prob(0, 0), static_cast<float>(LZERO));
}

TEST(MmfTied, IndexesCountDistinctObjectsMacrosFirst) {
  HmmSet hs = load_hmm_set({data("tied.mmf")}, data("tied.list"), MmfConfig{});
  EXPECT_EQ(hs.num_trans_indexed(), 2);
  EXPECT_EQ(hs.num_states_indexed(), 2);  // "shared" and b's state 3
  EXPECT_EQ(hs.find_physical("a")->states[1]->index, 1);
  EXPECT_EQ(hs.find_physical("b")->states[2]->index, 2);
  // g1 (macro) first, then shared's two other Gaussians, then b's state 3
  // (its empty component gets no index).
  EXPECT_EQ(hs.num_mix_indexed(), 5);
  EXPECT_EQ(hs.find_physical("b")->states[2]->streams[0].mix[1].pdf->index, 0);
}

TEST(MmfTied, TextRewriteMatchesHHEd) {
  ghtk::test::TempDir out;
  hhed({data("tied.mmf")}, data("tied.list"), out.path(), false);
  EXPECT_EQ(slurp(out / "tied.mmf"), slurp(data("tied.htk")));
}

TEST(MmfTied, BinaryMatchesHHEdAndReadsBack) {
  ghtk::test::TempDir out, back;
  hhed({data("tied.mmf")}, data("tied.list"), out.path(), true);
  EXPECT_EQ(slurp(out / "tied.mmf"), slurp(data("tied.htk.bin")));
  hhed({data("tied.htk.bin")}, data("tied.list"), back.path(), false);
  EXPECT_EQ(slurp(back / "tied.htk.bin"), slurp(data("tied.htk")));
}

TEST(MmfTied, NaturalByteOrderAsHtk) {
  // HHEd -C (NATURALWRITEORDER = T) -B: little-endian numbers.
  MmfConfig cfg;
  cfg.natural_write_order = cfg.natural_read_order = true;
  HmmSet hs = load_hmm_set({data("tied.mmf")}, data("tied.list"), cfg);
  fix_all_gconsts(hs);
  EXPECT_EQ(format_mmf(hs, 1, true, cfg), slurp(data("tied.htk.natbin")));
  HmmSet back = load_hmm_set({data("tied.htk.natbin")}, data("tied.list"), cfg);
  fix_all_gconsts(back);
  EXPECT_EQ(format_mmf(back, 1, false, cfg), slurp(data("tied.htk")));
}

TEST(MmfTied, UpdatingASharedMeanChangesEveryUseAndIsWrittenOnce) {
  HmmSet hs = load_hmm_set({data("tied.mmf")}, data("tied.list"), MmfConfig{});
  MacroEntry* mu = hs.find_macro('u', "mu1");
  ASSERT_TRUE(mu);
  mu->vec->v[0] = 9.0f;
  EXPECT_EQ(hs.find_physical("b")->states[1]->streams[0].mix[1].pdf->mean->v[0], 9.0f);
  std::string text = format_mmf(hs, 1, false, MmfConfig{});
  EXPECT_NE(text.find("~u \"mu1\"\n<MEAN> 3\n 9.000000e+00"), std::string::npos);
  EXPECT_EQ(text.find("9.000000e+00", text.find("9.000000e+00") + 1), std::string::npos);
}

TEST(MmfOdd, QuotedNamesDurationsSetIdAndDroppedComponents) {
  // Names with a space and a quote, <HMMSETID>, POISSOND durations, and a
  // component of weight <= MINMIX that HTK leaves out when writing.
  ghtk::test::TempDir out, bin;
  hhed({data("odd.mmf")}, data("odd.list"), out.path(), false);
  EXPECT_EQ(slurp(out / "odd.mmf"), slurp(data("odd.htk")));
  hhed({data("odd.mmf")}, data("odd.list"), bin.path(), true);
  EXPECT_EQ(slurp(bin / "odd.mmf"), slurp(data("odd.htk.bin")));
}

TEST(MmfFull, FullCovarianceMatchesHHEd) {
  ghtk::test::TempDir out;
  hhed({data("full.mmf")}, data("full.list"), out.path(), false);
  EXPECT_EQ(slurp(out / "full.mmf"), slurp(data("full.htk")));
}

TEST(MmfSplit, EachInputFileIsRewrittenIntoTheOutputDirectory) {
  ghtk::test::TempDir out;
  hhed({data("split1.mmf"), data("split2.mmf")}, data("tied.list"), out.path(), false);
  EXPECT_EQ(slurp(out / "split1.mmf"), slurp(data("split1.htk")));
  EXPECT_EQ(slurp(out / "split2.mmf"), slurp(data("split2.htk")));
}

TEST(MmfSplit, SaveWithExtensionsAndInPlaceNames) {
  MmfConfig cfg;
  ghtk::test::TempDir out;
  HmmSet hs = load_hmm_set({data("split1.mmf"), data("split2.mmf")}, data("tied.list"), cfg);
  save_hmm_set(hs, out.path() + "/", "", "mmf2", false, cfg);
  EXPECT_TRUE(ghtk::test::run("test -f '" + out / "split1.mmf2" + "'").status == 0);
  EXPECT_TRUE(ghtk::test::run("test -f '" + out / "split2.mmf2" + "'").status == 0);
}

TEST(MmfOrphans, ModelsWithoutAFileGoToOrphanMacroFile) {
  // Two single-model files and no MMF: HTK homes them in "newMacros".
  ghtk::test::TempDir dir;
  std::string proto = ghtk::test::golden("htk/hmm0/sil3");
  std::string text = slurp(proto);
  ghtk::test::spit(dir / "m1", text.substr(0, text.find("~h")) + "~h \"m1\"" + text.substr(text.find("~h") + 10));
  ghtk::test::spit(dir / "m2", text.substr(0, text.find("~h")) + "~h \"m2\"" + text.substr(text.find("~h") + 10));
  ghtk::test::spit(dir / "list", "m1\nm2\n");
  MmfConfig cfg;
  cfg.orphan_mac_file = dir / "orphans";
  HmmSet hs;
  make_hmm_set(hs, dir / "list");
  load_hmm_set(hs, dir.path(), "", cfg);
  save_hmm_set(hs, "", "", "", false, cfg);
  std::string out = slurp(dir / "orphans");
  EXPECT_NE(out.find("~h \"m1\""), std::string::npos);
  EXPECT_NE(out.find("~h \"m2\""), std::string::npos);
}

TEST(MacroHash, MatchesHtkOrder) {
  // HTK writes the grasp models in this order (DESIGN.md).
  std::vector<std::string> names = {"PE", "Add", "CMF", "Lat", "PMF", "PoD", "PoE", "PoH", "PoI",
                                    "PoS", "REL", "SIL", "TVI", "Tip", "Tpd", "TVII", "GARB"};
  for (size_t i = 1; i < names.size(); ++i) EXPECT_LT(macro_hash(names[i - 1]), macro_hash(names[i]));
  EXPECT_EQ(macro_hash("a"), 97u);
  EXPECT_EQ(macro_hash("ab"), (97u * 31 + 98) % 250007);
  // Bytes >= 128 count negative, as HTK's signed chars.
  EXPECT_EQ(macro_hash("\xff"), static_cast<uint32_t>(-1) % 250007);
}

TEST(MacroTable, NewestFirstWithinABucket) {
  HmmSet hs;
  // "Aa" and "BB" collide in a 31-multiplier hash.
  ASSERT_EQ(macro_hash("Aa"), macro_hash("BB"));
  hs.add_macro('u', "Aa", 1).vec = std::make_shared<ParamVec>();
  hs.add_macro('u', "BB", 1).vec = std::make_shared<ParamVec>();
  auto order = hs.table_order();
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0]->name, "BB");
  hs.delete_macro(*order[0]);
  EXPECT_EQ(hs.table_order().size(), 1u);
  EXPECT_EQ(hs.find_macro('u', "BB"), nullptr);
}

TEST(HmmList, LogicalAndPhysicalNames) {
  auto l = parse_hmm_list("a\n  b   x\n\n\"q r\" 'y'\n", "mem");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1].logical, "b");
  EXPECT_EQ(l[1].physical, "x");
  EXPECT_EQ(l[2].logical, "q r");
  EXPECT_EQ(l[2].physical, "y");
  EXPECT_EQ(l[0].physical, "a");
}

TEST(HmmList, SavedInTableOrderWithPhysicalNames) {
  HmmSet hs = load_hmm_set({data("tied.mmf")}, data("tied.list"), MmfConfig{});
  EXPECT_EQ(format_hmm_list(hs), "a\nb\nc b\n");
}

TEST(HmmList, NoListMeansEveryModelInTheFiles) {
  HmmSet hs = load_hmm_set({data("tied.mmf")}, "", MmfConfig{});
  EXPECT_EQ(hs.num_physical(), 2);
  EXPECT_EQ(hs.logical_names(), (std::vector<std::string>{"a", "b"}));
}

}  // namespace
