// Reading every golden MMF written by HTK 3.4.1 and writing it back must
// reproduce HTK's bytes (text and binary), through the library API.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/model/likelihood.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;
using ghtk::test::slurp;

namespace {

// What `HHEd -H f -M dir empty.hed models.lst` does: load with the list,
// refresh every gConst, save into a fresh directory.
std::string rewrite(const std::string& mmf, bool binary) {
  MmfConfig cfg;
  HmmSet hs = load_hmm_set({mmf}, golden("htk/models.lst"), cfg);
  fix_all_gconsts(hs);
  ghtk::test::TempDir dir;
  save_hmm_set(hs, dir.path(), "", "", binary, cfg);
  return slurp(dir / "hmmdefs");
}

// Same words, numbers within rel relative (abs near 0). HTK's own
// read-write cycle moves the last printed digit of some transition
// probabilities and gConsts, so rewritten files are compared this way.
void expect_close_text(const std::string& a, const std::string& b, double rel) {
  std::istringstream sa(a), sb(b);
  std::string wa, wb;
  int n = 0, bad = 0;
  while (true) {
    bool ea = !(sa >> wa), eb = !(sb >> wb);
    ASSERT_EQ(ea, eb) << "different lengths after " << n << " words";
    if (ea) break;
    ++n;
    char* end_a = nullptr;
    char* end_b = nullptr;
    double x = std::strtod(wa.c_str(), &end_a), y = std::strtod(wb.c_str(), &end_b);
    if (*end_a == 0 && *end_b == 0 && end_a != wa.c_str() && end_b != wb.c_str()) {
      if (std::fabs(x - y) > rel * std::max(std::fabs(x), std::fabs(y)) + 1e-12 && ++bad < 5)
        ADD_FAILURE() << "word " << n << ": " << wa << " vs " << wb;
    } else if (wa != wb && ++bad < 5) {
      ADD_FAILURE() << "word " << n << ": " << wa << " vs " << wb;
    }
  }
  EXPECT_EQ(bad, 0);
}

class GoldenMmf : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenMmf, TextRewriteMatchesWithinLastDigit) {
  std::string f = golden(GetParam());
  std::string ours = rewrite(f, false);
  expect_close_text(ours, slurp(f), 2e-6);
}

INSTANTIATE_TEST_SUITE_P(Htk, GoldenMmf,
                         ::testing::Values("htk/hmm0/hmmdefs", "htk/hmm1/hmmdefs", "htk/hmm2/hmmdefs",
                                           "htk/hmm3/hmmdefs", "htk/hmm4/hmmdefs", "htk/hmm10/hmmdefs",
                                           "formats/mmf/text/hmmdefs", "formats/mmf/bin2text/hmmdefs"));

TEST(GoldenMmf, TextToBinaryMatchesHHEd) {
  // HHEd -B -H mmf/text/hmmdefs -M mmf/bin empty.hed models.lst
  EXPECT_EQ(rewrite(golden("formats/mmf/text/hmmdefs"), true), slurp(golden("formats/mmf/bin/hmmdefs")));
}

TEST(GoldenMmf, BinaryToTextMatchesHHEd) {
  // HHEd -H mmf/bin/hmmdefs -M mmf/bin2text empty.hed models.lst
  EXPECT_EQ(rewrite(golden("formats/mmf/bin/hmmdefs"), false), slurp(golden("formats/mmf/bin2text/hmmdefs")));
}

TEST(GoldenMmf, TextBinaryTextRoundTripThroughApi) {
  MmfConfig cfg;
  HmmSet hs = load_hmm_set({golden("formats/mmf/text/hmmdefs")}, golden("htk/models.lst"), cfg);
  fix_all_gconsts(hs);
  ghtk::test::TempDir bin, txt;
  save_hmm_set(hs, bin.path(), "", "", true, cfg);
  HmmSet hb = load_hmm_set({bin / "hmmdefs"}, golden("htk/models.lst"), cfg);
  fix_all_gconsts(hb);
  save_hmm_set(hb, txt.path(), "", "", false, cfg);
  EXPECT_EQ(slurp(txt / "hmmdefs"), slurp(golden("formats/mmf/bin2text/hmmdefs")));
}

class GoldenSingle : public ::testing::TestWithParam<const char*> {};

// HCompV's outputs: single-model files with ~o, rewritten in place.
TEST_P(GoldenSingle, SingleModelFileRewrite) {
  std::string f = golden(GetParam());
  MmfConfig cfg;
  HmmSet hs = load_single_hmm({}, f, cfg);
  ASSERT_EQ(hs.num_physical(), 1);
  EXPECT_EQ(format_hmm_file(hs, *hs.physical_hmms()[0], false, cfg), slurp(f));
}

INSTANTIATE_TEST_SUITE_P(Htk, GoldenSingle,
                         ::testing::Values("htk/hmm0/lr9", "htk/hmm0/sil3", "htk/hmm0/garb5"));

// HInit/HRest: -H hmm0/macros plus one model, saved into -M: the macros
// file and the model come out as HTK wrote them.
TEST(GoldenSingle, ModelWithMacroFileSavedAsHInitDoes) {
  for (const char* dir : {"htk/hmm1", "htk/hmm2"})
    for (const char* model : {"PoS", "SIL", "GARB"}) {
      MmfConfig cfg;
      HmmSet hs = load_single_hmm({golden("htk/hmm0/macros")}, golden(std::string(dir) + "/" + model), cfg);
      ghtk::test::TempDir out;
      save_hmm_set(hs, out.path(), "", "", false, cfg);
      EXPECT_EQ(slurp(out / "macros"), slurp(golden(std::string(dir) + "/macros"))) << dir;
      SCOPED_TRACE(std::string(dir) + "/" + model);
      expect_close_text(slurp(out / model), slurp(golden(std::string(dir) + "/" + model)), 2e-6);
    }
}

// The ~h block of model `name` in an MMF's text.
std::string model_block(const std::string& mmf, const std::string& name) {
  size_t b = mmf.find("~h \"" + name + "\"");
  size_t e = mmf.find("<ENDHMM>\n", b);
  return b == std::string::npos || e == std::string::npos ? "" : mmf.substr(b, e + 9 - b);
}

// HHEd -H hmm0/macros -d hmm1 -w hmm1/hmmdefs: models from single files
// merged into one MMF (with the three models whose files are kept).
TEST(GoldenMmf, MergedIntoOneFileAsHHEdW) {
  MmfConfig cfg;
  ghtk::test::TempDir out;
  ghtk::test::spit(out / "list", "PoS\nSIL\nGARB\n");
  HmmSet hs;
  add_mmf(hs, golden("htk/hmm0/macros"));
  make_hmm_set(hs, out / "list");
  load_hmm_set(hs, golden("htk/hmm1"), "", cfg);
  save_in_one_file(hs, out / "hmmdefs");
  save_hmm_set(hs, "", "", "", false, cfg);
  std::string want = slurp(golden("htk/hmm1/hmmdefs"));
  std::string expected = want.substr(0, want.find("~h ")) + model_block(want, "PoS") +
                         model_block(want, "SIL") + model_block(want, "GARB");
  expect_close_text(slurp(out / "hmmdefs"), expected, 2e-6);
}

}  // namespace
