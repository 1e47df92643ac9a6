// HHEd's XF and MMFs carrying input transforms (~j, <INPUTXFORM>) against
// HTK 3.4.1 (tests/golden/inxform): every output file byte for byte, text
// and binary, and HTK's errors; and the tools that read observations
// refusing a set with an input transform (ours does not apply it yet).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "tests/support/testing.h"
#include "tests/tools/golden_runs.h"

using namespace ghtk::test;

namespace {

// The run of `command` in a fresh copy of in/ plus the files given.
RunResult run_in_inputs(const std::string& command, const std::vector<std::pair<std::string, std::string>>& files) {
  TempDir d;
  copy_inputs("inxform", d);
  for (const auto& [name, text] : files) spit(d / name, text);
  return run(command, d.path());
}

}  // namespace

TEST(HHEdInputXForm, OutputsMatchHtk) { expect_golden_outputs("inxform"); }

TEST(HHEdInputXForm, ErrorsAsHtk) { expect_golden_errors("inxform"); }

// HTK's HVite and HERest would transform the observations; ours stops
// with an error rather than decode or train without the transform.
TEST(HHEdInputXForm, ToolsReadingObservationsRefuseTheSet) {
  const RunResult v = run_in_inputs(
      "HVite -H xfset.mmf -w net words list none.feat",
      {{"words", "a a\nb b\n"},
       {"net", "VERSION=1.0\nN=3 L=2\nI=0 W=!NULL\nI=1 W=a\nI=2 W=!NULL\nJ=0 S=0 E=1\nJ=1 S=1 E=2\n"}});
  EXPECT_EQ(v.status, 999 % 256) << v.err;
  EXPECT_NE(v.err.find("ERROR [+999]  SetParmHMMSet: input transforms (<INPUTXFORM>) are not applied"),
            std::string::npos)
      << v.err;
  const RunResult h = run_in_inputs("HERest -H xfset.mmf -M . list none.feat", {});
  EXPECT_EQ(h.status, 999 % 256) << h.err;
  EXPECT_NE(h.err.find("SetParmHMMSet: input transforms"), std::string::npos) << h.err;
}

// A damaged transform file: HTK 3.4.1 prints its syntax error and then
// crashes (segmentation fault); ours stops at the syntax error.
TEST(HHEdInputXForm, BadTransformFileIsASyntaxError) {
  const RunResult r = run_in_inputs("HHEd -H hmm0.mmf -w out.mmf bad.hed list",
                                    {{"bad.xf", "<MMFIDMASK> *\n<USER>\n<VECSIZE> 2\n"}, {"bad.hed", "XF bad.xf\n"}});
  EXPECT_EQ(r.status, 7050 % 256);
  EXPECT_NE(r.err.find("ERROR [+7050]  HMError: <LINXFORM> symbol expected at line 3/col"), std::string::npos)
      << r.err;
}
