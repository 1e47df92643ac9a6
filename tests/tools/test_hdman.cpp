// HDMan end to end against HTK 3.4.1 (tests/golden/dict): dictionaries,
// phone lists, logs and traces of every commands.txt run, and HTK's exit
// codes and messages for bad scripts, dictionaries and files.
#include <gtest/gtest.h>

#include "tests/support/testing.h"
#include "tests/tools/golden_runs.h"

using namespace ghtk::test;

TEST(HDManTool, OutputsMatchHtk) { expect_golden_outputs("dict"); }

TEST(HDManTool, ErrorsAsHtk) { expect_golden_errors("dict"); }

TEST(HDManTool, CommandSummaryForQ) {
  RunResult r = run("HDMan -Q");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("RS system    - remove stress marking: system = cmu"), std::string::npos);
}

TEST(HDManTool, OutputNotCreatedWithO) {
  TempDir d;
  copy_inputs("dict", d);
  RunResult r = run("HDMan -o out beep", d.path());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d / "out"));
}
