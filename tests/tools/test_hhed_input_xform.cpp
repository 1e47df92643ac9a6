// HHEd's XF and MMFs carrying input transforms (~j, <INPUTXFORM>) against
// HTK 3.4.1 (tests/golden/inxform): every output file byte for byte, text
// and binary, and HTK's errors. Applying the transforms to observations:
// test_apply_xform.cpp.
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

// A damaged transform file: HTK 3.4.1 prints its syntax error and then
// crashes (segmentation fault); ours stops at the syntax error.
TEST(HHEdInputXForm, BadTransformFileIsASyntaxError) {
  const RunResult r = run_in_inputs("HHEd -H hmm0.mmf -w out.mmf bad.hed list",
                                    {{"bad.xf", "<MMFIDMASK> *\n<USER>\n<VECSIZE> 2\n"}, {"bad.hed", "XF bad.xf\n"}});
  EXPECT_EQ(r.status, 7050 % 256);
  EXPECT_NE(r.err.find("ERROR [+7050]  HMError: <LINXFORM> symbol expected at line 3/col"), std::string::npos)
      << r.err;
}
