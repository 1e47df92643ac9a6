// Every tool in the build's bin/ prints its usage for --help, as for no
// arguments, and exits 0; any other --word stays HTK's unknown switch.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/testing.h"

using namespace ghtk::test;

TEST(ToolHelp, EveryToolPrintsUsageForHelp) {
  int tools = 0;
  for (const auto& e : std::filesystem::directory_iterator(tool_dir())) {
    const std::string name = e.path().filename().string();
    RunResult help = run(name + " --help");
    EXPECT_EQ(help.status, 0) << name << help.err;
    EXPECT_NE(help.out.find("USAGE: " + name + " "), std::string::npos) << name << help.out;
    EXPECT_EQ(help.out, run(name).out) << name;
    ++tools;
  }
  EXPECT_GE(tools, 16);
}

TEST(ToolHelp, OtherDoubleDashWordsAreUnknownSwitches) {
  RunResult r = run("HList --helpme x");
  EXPECT_EQ(r.status, 1119 % 256);
  EXPECT_NE(r.err.find("HList: Unknown switch"), std::string::npos) << r.err;
}
