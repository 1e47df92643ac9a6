// Tied-mixture (<TMix>, TIEDHS) and discrete (<DProb>, DISCRETEHS) sets:
// HTK 3.4.1's files (tests/golden/tiedmix/README.md) read and written
// back byte for byte, text and binary, and the errors of these forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::slurp;

namespace {

std::string data(const std::string& f) { return ghtk::test::source("tests/golden/tiedmix/" + f); }

HmmSet load(const std::string& f) { return load_hmm_set({data(f)}, data("list"), MmfConfig{}); }

std::string rewrite(const std::string& f, bool binary) { return format_mmf(load(f), 1, binary, MmfConfig{}); }

// A set from text written to a temporary MMF.
HmmSet load_text(const std::string& text) {
  ghtk::test::TempDir dir;
  std::string f = dir / "mmf";
  std::ofstream(f, std::ios::binary) << text;
  return load_hmm_set({f}, "", MmfConfig{});
}

// Loading `text` fails with HtkError `code` whose message holds `what`.
void expect_load_error(const std::string& text, int code, const std::string& what) {
  try {
    load_text(text);
    ADD_FAILURE() << "loaded without error";
  } catch (const HtkError& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

const char* kDiscHeader = "~o <STREAMINFO> 1 1 <VECSIZE> 1 <NULLD> <USER_V>\n";

std::string disc_model(const std::string& dprob, int symbols = 4) {
  return std::string(kDiscHeader) + "~h \"a\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2 <NUMMIXES> " +
         std::to_string(symbols) + " <DPROB> " + dprob + "\n<TRANSP> 3\n 0 1 0\n 0 0.5 0.5\n 0 0 0\n<ENDHMM>\n";
}

// A binary MMF split into its bytes without the <TransP> blocks and the
// blocks' floats: HTK's own read-write cycle (float logs and back) moves
// the last bit of some transition probabilities.
std::pair<std::string, std::vector<float>> split_transp(const std::string& bin) {
  std::pair<std::string, std::vector<float>> out;
  const std::string key(":\x1b\x00\x05", 4);  // :TransP, size 5
  size_t pos = 0;
  for (size_t at; (at = bin.find(key, pos)) != std::string::npos; pos = at + 4 + 100) {
    out.first += bin.substr(pos, at - pos);
    for (int i = 0; i < 25; ++i) {
      const unsigned char* b = reinterpret_cast<const unsigned char*>(bin.data() + at + 4 + 4 * i);
      uint32_t u = (uint32_t(b[0]) << 24) | (uint32_t(b[1]) << 16) | (uint32_t(b[2]) << 8) | b[3];
      float f;
      std::memcpy(&f, &u, 4);
      out.second.push_back(f);
    }
  }
  out.first += bin.substr(pos);
  return out;
}

// Equal but for <TRANSP> rows, whose numbers agree within rel.
void expect_same_text(const std::string& a, const std::string& b, double rel) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  int line = 0;
  while (true) {
    bool ea = !std::getline(sa, la), eb = !std::getline(sb, lb);
    ASSERT_EQ(ea, eb) << "different lengths after line " << line;
    if (ea) break;
    ++line;
    if (la == lb) continue;
    std::istringstream na(la), nb(lb);
    double x, y;
    int n = 0;
    while (na >> x && nb >> y) {
      EXPECT_NEAR(x, y, rel * std::max(std::fabs(x), std::fabs(y))) << "line " << line;
      ++n;
    }
    EXPECT_EQ(n, 5) << "line " << line << ": " << la << " vs " << lb;  // a transition row
  }
}

void expect_same_binary(const std::string& a, const std::string& b) {
  auto [ra, ta] = split_transp(a);
  auto [rb, tb] = split_transp(b);
  EXPECT_EQ(ra, rb);
  ASSERT_EQ(ta.size(), tb.size());
  for (size_t i = 0; i < ta.size(); ++i) EXPECT_NEAR(ta[i], tb[i], 2e-7) << i;
}

}  // namespace

TEST(DiscreteMmf, ReadsShortsAndRuns) {
  HmmSet hs = load("disc.mmf");
  EXPECT_EQ(hs.kind, HSetKind::Discrete);
  const StreamElem& se = hs.find_physical("S")->state(1).streams[0];
  ASSERT_EQ(se.dprob.size(), 64u);
  EXPECT_TRUE(se.mix.empty());
  EXPECT_EQ(se.dprob[0], 5426);           // " 5426 24704*14 20815 ..."
  EXPECT_EQ(se.dprob[14], 24704);
  EXPECT_EQ(se.dprob[15], 20815);
  EXPECT_EQ(hs.opts.cov_kind, CovKind::Null);  // no Gaussians: none written
}

TEST(DiscreteMmf, TextAndBinaryRoundTripsAreHHEds) {
  EXPECT_EQ(rewrite("disc.mmf", false), slurp(data("disc.mmf")));
  EXPECT_EQ(rewrite("disc_b.mmf", true), slurp(data("disc_b.mmf")));
  EXPECT_EQ(rewrite("disc.mmf", true), slurp(data("disc_b.mmf")));   // shorts: exact in text
  EXPECT_EQ(rewrite("disc_b.mmf", false), slurp(data("disc.mmf")));
}

TEST(DiscreteMmf, SingleModelFileAsHERestWroteIt) {
  HmmSet hs = load_single_hmm({}, data("disc/S"), MmfConfig{});
  MmfConfig cfg;
  cfg.save_glob_opts = true;
  EXPECT_EQ(format_hmm_file(hs, *hs.physical_hmms()[0], false, cfg), slurp(data("disc/S")));
}

TEST(DiscreteMmf, NineValuesALineAndFinalNewline) {
  // p = 1/55, 2/55, .. 10/55 (runs count as one value)
  HmmSet hs = load_text(disc_model("9504 7860 6898 6216 5687 5254 4889 4572 4293 4043", 10));
  std::string out = format_mmf(hs, 1, false, MmfConfig{});
  EXPECT_NE(out.find("<DPROB>\n 9504 7860 6898 6216 5687 5254 4889 4572 4293\n 4043\n<TRANSP>"), std::string::npos)
      << out;
  hs = load_text(disc_model("3288*3 3288", 4));
  out = format_mmf(hs, 1, false, MmfConfig{});
  EXPECT_NE(out.find("<DPROB>\n 3288*4\n<TRANSP>"), std::string::npos) << out;
}

TEST(DiscreteMmf, ProbabilitiesMustSumToOne) {
  // exp(d / -2371.8): 1000 -> 0.66 each, far from 1 in sum
  expect_load_error(disc_model("1000*4"), 7031, "CheckStream");
}

TEST(DiscreteMmf, WideStreamNeedsVQData) {
  std::string t = disc_model("3288*4");
  t.replace(t.find("1 1 <VECSIZE> 1"), 15, "1 2 <VECSIZE> 2");
  t.replace(t.find("<USER_V>"), 8, "<USER>");
  expect_load_error(t, 7031, "CheckDiscrete: stream width not equal to 1");
}

TEST(DiscreteMmf, MissingWeightIsAnError) {
  expect_load_error(disc_model("3288*2 3288 <TRANSP>"), 7050, "Discrete Weight expected");
}

TEST(TiedMmf, PoolIsTheNumberedMixMacros) {
  HmmSet hs = load("tied.mmf");
  EXPECT_EQ(hs.kind, HSetKind::Tied);
  ASSERT_EQ(hs.tied_pools.size(), 1u);
  EXPECT_EQ(hs.tied_pools[0].name, "TM_1_");
  ASSERT_EQ(hs.tied_pools[0].mixes.size(), 12u);
  EXPECT_EQ(hs.tied_pools[0].mixes[6], hs.find_macro('m', "TM_1_7")->mix);
  const StreamElem& se = hs.find_physical("S")->state(2).streams[0];
  ASSERT_EQ(se.num_mix(), 12);
  EXPECT_EQ(se.mix[11].pdf, hs.tied_pools[0].mixes[11]);
  float sum = 0;
  for (const MixtureElem& me : se.mix) sum += me.weight;
  EXPECT_NEAR(sum, 1.0, 1e-5);
}

TEST(TiedMmf, TextAndBinaryRoundTripsAreHTKs) {
  // Byte for byte but the transition probabilities: a last digit (text)
  // or bit (binary) moves there, as in HTK's own rewrites (mmf golden tests).
  expect_same_text(rewrite("tied.mmf", false), slurp(data("tied.mmf")), 2e-6);
  expect_same_binary(rewrite("tied_b.mmf", true), slurp(data("tied_b.mmf")));
  expect_same_text(rewrite("tied_b.mmf", false), slurp(data("tied.mmf")), 2e-6);  // one HERest run, two forms
  expect_same_text(rewrite("tied_hk.mmf", false), slurp(data("tied_hk.mmf")), 2e-6);
}

TEST(TiedMmf, UnknownPoolMacroIsAnError) {
  std::string t = slurp(data("tied.mmf"));
  t.replace(t.find("~m \"TM_1_7\""), 11, "~m \"TM_X_7\"");
  expect_load_error(t, 7035, "GetTiedMixtures: Unknown tied mix macro name TM_1_7");
}

TEST(TiedMmf, OnePoolNameAStream) {
  std::string t = slurp(data("tied.mmf"));
  size_t second = t.find("<TMIX> \"TM_1_\"", t.find("<TMIX> \"TM_1_\"") + 1);
  t.replace(second, 14, "<TMIX> \"TM_2_\"");
  expect_load_error(t, 7050, "Bad Generic ~m Macro Name in TMix");
}

TEST(TiedMmf, TiedAndDiscreteCannotMix) {
  std::string t = slurp(data("tied.mmf"));
  size_t at = t.find("<TMIX>");
  size_t end = t.find("<STATE>", at);
  t.replace(at, end - at, "<DPROB> 5000*12\n");
  expect_load_error(t, 7032, "GetStream: change to TIEDHS from other than PLAINHS");
}
