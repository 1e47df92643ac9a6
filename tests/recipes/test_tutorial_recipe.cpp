// The HTK Book tutorial recipe (recipes/tutorial) run with our tools on the
// committed coded corpus, against HTK 3.4.1's outputs of the same run
// (tests/golden/tutorial/README.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "tests/support/testing.h"

using namespace ghtk;

namespace {
std::string recipe() { return test::source("recipes/tutorial/run.sh"); }
std::string golden(const std::string& rel) { return test::source("tests/golden/tutorial/" + rel); }

// Each line of text, with the fields from the (n+1)th on dropped.
std::string first_fields(const std::string& text, int n) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string w, kept;
    for (int i = 0; i < n && words >> w; ++i) kept += (i ? " " : "") + w;
    out += kept + "\n";
  }
  return out;
}

test::RunResult run_recipe(const std::string& path, const std::string& dir) {
  return test::run("PATH=" + path + ":$PATH " + recipe() + " --data " + golden("in") + " --out run", dir);
}
}  // namespace

TEST(TutorialRecipe, MatchesHtkFromCodedFiles) {
  test::TempDir dir;
  auto r = run_recipe(test::tool_dir(), dir.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  // HTK is deterministic on these: byte for byte.
  for (const char* f : {"dict", "monophones1", "phones0.mlf", "aligned.mlf", "wintri.mlf", "triphones1",
                        "fulllist", "trees", "tiedlist"})
    EXPECT_EQ(test::slurp(dir / ("run/" + std::string(f))), test::slurp(golden("out/" + std::string(f)))) << f;
  EXPECT_EQ(test::without_date(test::slurp(dir / "run/logs/hresults.log")),
            test::without_date(test::slurp(golden("out/hresults.log"))));
  // Words and times; the scores agree to ~3e-5 (HTK's float accumulators).
  EXPECT_EQ(first_fields(test::slurp(dir / "run/recout.mlf"), 3),
            first_fields(test::slurp(golden("out/recout.mlf")), 3));
  EXPECT_NE(r.out.find("WORD: %Corr=92.98, Acc=89.47 [H=106, D=5, S=3, I=4, N=114]"), std::string::npos) << r.out;
}

TEST(TutorialRecipe, FailingStepStopsWithItsName) {
  test::TempDir dir;
  std::filesystem::create_directory(dir / "tools");
  test::spit(dir / "tools/HLEd", "#!/bin/sh\necho 'HLEd: broken on purpose' >&2\nexit 1\n");
  std::filesystem::permissions(dir / "tools/HLEd", std::filesystem::perms::owner_all);
  auto r = run_recipe((dir / "tools") + ":" + test::tool_dir(), dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("step failed: hled0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("broken on purpose"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "run/recout.mlf"));

  r = test::run(recipe() + " --bogus", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown option --bogus"), std::string::npos) << r.err;
}
