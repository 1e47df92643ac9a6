// Input transforms applied to the observations, against HTK 3.4.1
// (tests/golden/applyxform): a model set's own transform (a full 39x39 one
// with a bias and a <LOGDET>, a 13->10 <PREQUAL> one) and MATTRANFN's
// (a 39->26 projection) in HCompV, HInit, HRest, HERest, HVite, HList and
// HCopy, and HTK's errors. HERest's models agree with HTK's within its
// float accumulators; everything else byte for byte.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"
#include "tests/tools/golden_runs.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

const char* kFolder = "applyxform";

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// HERest's trace: the same lines, a number at the end of a line within
// rel 1e-5 of HTK's (its float accumulators against our exact ones).
void expect_close_trace(const std::string& ours, const std::string& htk, const std::string& what) {
  const std::vector<std::string> a = lines_of(ours), b = lines_of(htk);
  ASSERT_EQ(a.size(), b.size()) << what << "\n" << ours;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;
    const size_t pa = a[i].rfind(' '), pb = b[i].rfind(' ');
    ASSERT_EQ(a[i].substr(0, pa), b[i].substr(0, pb)) << what;
    const double x = std::atof(a[i].c_str() + pa), y = std::atof(b[i].c_str() + pb);
    EXPECT_TRUE(close_rel(x, y, 1e-5, 1e-9)) << what << ": " << a[i] << " vs " << b[i];
  }
}

// An MMF HERest wrote: the options and transform exactly as HTK's, the
// models' values within HERest's tolerance.
void expect_close_models(const std::string& ours, const std::string& htk, const std::string& list,
                         const std::string& what) {
  const std::string a = slurp(ours), b = slurp(htk);
  EXPECT_EQ(a.substr(0, a.find("~h")), b.substr(0, b.find("~h"))) << what;
  double worst = 0.0;
  EXPECT_EQ(compare_sets(load_mmf(ours, list), load_mmf(htk, list), 1e-4, 1e-6, &worst), 0) << what;
}

}  // namespace

TEST(ApplyInputXForm, ToolsMatchHtk) {
  const std::string htk = source(std::string("tests/golden/") + kFolder + "/htk/");
  for (const GoldenRun& g : golden_runs(kFolder, "commands.txt", "|")) {
    TempDir d;
    copy_inputs(kFolder, d);
    const RunResult r = run(g.command, d.path());
    ASSERT_EQ(r.status, 0) << g.name << ": " << r.err;
    const bool herest = g.name.rfind("herest", 0) == 0;
    if (herest)
      expect_close_trace(r.out, slurp(htk + g.name + "/stdout"), g.name);
    else
      EXPECT_EQ(r.out, slurp(htk + g.name + "/stdout")) << g.name;
    for (const std::string& f : g.files) {
      if (herest) {
        const std::string list = d / ("list" + g.name.substr(6, 2));
        expect_close_models(d / f, htk + g.name + "/" + f, list, g.name);
      } else {
        EXPECT_EQ(slurp(d / f), slurp(htk + g.name + "/" + f)) << g.name << ": " << f;
      }
    }
  }
}

TEST(ApplyInputXForm, ErrorsAsHtk) { expect_golden_errors(kFolder); }

// HVite -R (ours) takes its frames as the models' observations: a set with
// an input transform is refused rather than decoded untransformed.
TEST(ApplyInputXForm, StreamingRefusesATransformedSet) {
  TempDir d;
  copy_inputs(kFolder, d);
  spit(d / "net",
       "VERSION=1.0\nN=3 L=2\nI=0 W=!NULL\nI=1 W=proto39\nI=2 W=!NULL\nJ=0 S=0 E=1\nJ=1 S=1 E=2\n");
  const RunResult r =
      run("HVite -R text -C config -H hrest39/proto39 -w net dict39 list39 < /dev/null", d.path());
  EXPECT_EQ(r.status, 3230 % 256) << r.err;
  EXPECT_NE(r.err.find("ERROR [+3230]  HVite: streaming (-R) does not apply the models' input transform"),
            std::string::npos)
      << r.err;
}
