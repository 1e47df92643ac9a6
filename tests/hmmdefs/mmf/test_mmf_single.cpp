// Single-model definition files (prototypes, HCompV/HInit/HRest outputs):
// naming, options, binary form, entry-to-exit transitions.
#include <gtest/gtest.h>

#include <cmath>

#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;
using ghtk::test::slurp;

namespace {

TEST(SingleModel, PrototypeLoadsWithNameFromFile) {
  HmmSet hs = load_single_hmm({}, golden("htk/proto/lr9"), MmfConfig{});
  ASSERT_EQ(hs.num_physical(), 1);
  const HmmDef& h = *hs.physical_hmms()[0];
  EXPECT_EQ(h.name, "lr9");
  EXPECT_EQ(hs.find_logical("lr9"), &h);
  EXPECT_EQ(h.num_states, 11);
  EXPECT_EQ(hs.opts.vec_size, 33);
  EXPECT_EQ(hs.opts.parm_kind, ParmKind(USER));
  EXPECT_EQ(hs.opts.cov_kind, CovKind::Diag);
  const MixPdf& g = *h.states[1]->streams[0].mix[0].pdf;
  EXPECT_NEAR(g.gconst, 33 * std::log(2 * M_PI), 1e-4);  // no <GCONST>: computed
  EXPECT_NEAR(h.trans->prob(1, 1), 0.6, 1e-7);
  EXPECT_NEAR(h.trans->prob(1, 2), 0.4, 1e-7);
  EXPECT_EQ(h.trans->prob(1, 3), 0.0);
}

TEST(SingleModel, NameInsideMustMatchFileName) {
  ghtk::test::TempDir dir;
  ghtk::test::spit(dir / "other", slurp(golden("htk/proto/lr9")));
  HtkError e = ghtk::test::expect_htk_error([&] { load_single_hmm({}, dir / "other", MmfConfig{}); });
  EXPECT_EQ(e.frames().front().code, 7050);
  EXPECT_NE(e.frames().front().text.find("Inconsistent HMM macro name lr9"), std::string::npos) << e.what();
}

TEST(SingleModel, ExtensionIsKeptForLoadingAndSaving) {
  ghtk::test::TempDir dir, out;
  std::string text = slurp(golden("htk/hmm0/sil3"));
  ghtk::test::spit(dir / "sil3.hmm", text);
  MmfConfig cfg;
  HmmSet hs = load_single_hmm({}, dir / "sil3.hmm", cfg);
  EXPECT_EQ(hs.physical_hmms()[0]->name, "sil3");
  save_hmm_set(hs, out.path(), "hmm", "", false, cfg);
  EXPECT_EQ(slurp(out / "sil3.hmm"), text);
}

TEST(SingleModel, BinaryFileRoundTrip) {
  MmfConfig cfg;
  HmmSet hs = load_single_hmm({}, golden("htk/hmm0/garb5"), cfg);
  ghtk::test::TempDir dir;
  save_hmm_set(hs, dir.path(), "", "", true, cfg);
  HmmSet back = load_single_hmm({}, dir / "garb5", cfg);
  EXPECT_EQ(format_hmm_file(back, *back.physical_hmms()[0], false, cfg),
            format_hmm_file(hs, *hs.physical_hmms()[0], false, cfg));
}

TEST(SingleModel, WithoutGlobalOptionsWhenConfigured) {
  MmfConfig cfg;
  cfg.save_glob_opts = false;
  HmmSet hs = load_single_hmm({}, golden("htk/hmm0/sil3"), cfg);
  std::string text = format_hmm_file(hs, *hs.physical_hmms()[0], false, cfg);
  EXPECT_EQ(text.rfind("~h \"sil3\"\n<BEGINHMM>", 0), 0u);
}

TEST(SingleModel, EntryToExitTransitionKeptOnlyWhenAllowed) {
  ghtk::test::TempDir dir;
  ghtk::test::spit(dir / "t", "~o <VECSIZE> 1 <USER>\n~h \"t\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2 "
                              "<MEAN> 1 0 <VARIANCE> 1 1\n<TRANSP> 3\n0 0.6 0.4\n0 0.5 0.5\n0 0 0\n<ENDHMM>\n");
  HmmSet plain = load_single_hmm({}, dir / "t", MmfConfig{});
  const TransMat& a = *plain.physical_hmms()[0]->trans;
  EXPECT_EQ(a.prob(0, 2), 0.0);  // HTK drops the tee transition and renormalises
  EXPECT_NEAR(a.prob(0, 1), 1.0, 1e-7);
  HmmSet tee;
  tee.allow_tee = true;
  make_one_hmm(tee, "t");
  load_hmm_set(tee, dir.path(), "", MmfConfig{});
  EXPECT_NEAR(tee.physical_hmms()[0]->trans->prob(0, 2), 0.4, 1e-7);
}

TEST(SingleModel, OptionsInsideTheModelAsInTheHtkBook) {
  // "~h name <BeginHMM> <VecSize> n <KIND> <NumStates> N ..." without ~o.
  ghtk::test::TempDir dir;
  ghtk::test::spit(dir / "proto", "~h \"proto\"\n<BeginHMM>\n  <VecSize> 2 <MFCC_0> <NullD> <DiagC>\n"
                                  "  <NumStates> 3\n  <State> 2 <Mean> 2 0.0 0.0 <Variance> 2 1.0 1.0\n"
                                  "  <TransP> 3 0.0 1.0 0.0 0.0 0.9 0.1 0.0 0.0 0.0\n<EndHMM>\n");
  MmfConfig cfg;
  HmmSet hs = load_single_hmm({}, dir / "proto", cfg);
  EXPECT_EQ(hs.opts.vec_size, 2);
  EXPECT_EQ(hs.opts.parm_kind, ParmKind(MFCC | HASZEROC));
  EXPECT_EQ(format_hmm_file(hs, *hs.physical_hmms()[0], false, cfg).substr(0, 65),
            "~o\n<STREAMINFO> 1 2\n<VECSIZE> 2<NULLD><MFCC_0><DIAGC>\n~h \"proto\"\n");
}

TEST(SingleModel, UnloadedModelCannotBeWritten) {
  HmmSet hs;
  make_one_hmm(hs, "x");
  EXPECT_EQ(ghtk::test::expect_htk_error([&] { format_hmm_file(hs, *hs.physical_hmms()[0], false, MmfConfig{}); })
                .code(),
            7030);
}

TEST(Options, ChangingFrozenOptionsWarnsAsHtk) {
  ghtk::test::TempDir dir;
  ghtk::test::spit(dir / "o1", "~o <VECSIZE> 2 <USER>\n");
  ghtk::test::spit(dir / "o2", "~o <VECSIZE> 2 <MFCC>\n~h \"m\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2 <MEAN> 2 0 0 "
                               "<VARIANCE> 2 1 1 <TRANSP> 3 0 1 0 0 0.5 0.5 0 0 0 <ENDHMM>\n");
  std::FILE* f = std::tmpfile();
  Reporter rep("HHEd", f);
  HmmSet hs = load_hmm_set({dir / "o1", dir / "o2"}, "", MmfConfig{}, &rep);
  EXPECT_EQ(hs.opts.parm_kind, ParmKind(MFCC));
  std::rewind(f);
  char buf[256] = {0};
  size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_EQ(std::string(buf, n), " WARNING [-7032]  OWarn: change HMM Set parmKind in HHEd\n");
}

}  // namespace
