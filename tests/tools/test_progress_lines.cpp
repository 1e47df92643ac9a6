// The tools' progress lines: on a terminal (script(1) gives the tool one)
// HERest, HVite, HCopy, HInit and HCompV show files done on standard error;
// with standard error going to a file or a pipe there is none, so logs
// stay as HTK writes them.
#include <gtest/gtest.h>

#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

struct Case {
  const char* tool;
  std::string args;
};

std::vector<Case> cases(const TempDir& d) {
  const std::string h = golden("htk");
  const std::string common = " -C " + h + "/config -S " + (d / "files.scp");
  return {
      {"HERest", common + " -I " + golden("corpus/ref.mlf") + " -H " + h + "/hmm10/hmmdefs -M " +
                     d.path() + " " + h + "/models.lst"},
      {"HVite", common + " -i " + (d / "out.mlf") + " -H " + h + "/hmm10/hmmdefs -w " + h +
                    "/grasp.slf " + h + "/dict " + h + "/models.lst"},
      {"HInit", common + " -I " + golden("corpus/ref.mlf") + " -l REL -H " + h +
                    "/hmm0/macros -M " + d.path() + " " + h + "/proto/lr9"},
      {"HCompV", common + " -M " + d.path() + " " + h + "/proto/lr9"},
      {"HCopy", " -C " + h + "/config -S " + (d / "copy.scp")},
  };
}

void write_lists(const TempDir& d) {
  std::string files, copies;
  for (const char* f : {"u1_train_001", "u1_train_002", "u1_train_003"}) {
    files += golden(std::string("corpus/data/") + f + ".usr") + "\n";
    copies += golden(std::string("corpus/data/") + f + ".usr") + " " + (d / f) + ".usr\n";
  }
  spit(d / "files.scp", files);
  spit(d / "copy.scp", copies);
}

}  // namespace

TEST(ProgressLines, ShownOnATerminal) {
  TempDir d;
  write_lists(d);
  for (const Case& c : cases(d)) {
    RunResult r = run("script -qefc '" + tool(c.tool) + c.args + "' /dev/null", d.path());
    EXPECT_EQ(r.status, 0) << c.tool << "\n" << r.out;
    EXPECT_NE(r.out.find(std::string(c.tool) + ": 3/3 files"), std::string::npos)
        << c.tool << "\n" << r.out;
  }
}

TEST(ProgressLines, NeverInLogs) {
  TempDir d;
  write_lists(d);
  for (const Case& c : cases(d)) {
    RunResult r = run(tool(c.tool) + c.args, d.path());
    EXPECT_EQ(r.status, 0) << c.tool << "\n" << r.err;
    EXPECT_EQ(r.err.find(" files"), std::string::npos) << c.tool << "\n" << r.err;
    EXPECT_EQ(r.out.find("3/3 files"), std::string::npos) << c.tool << "\n" << r.out;
  }
}
