// The grasp recipe end to end in its reduced mode, as CI runs it, and its
// behaviour when a step fails.
#include <gtest/gtest.h>

#include <filesystem>

#include "grasp/results_text.h"
#include "tests/support/testing.h"

using namespace ghtk;

namespace {
std::string tools_dir() { return test::tool_dir(); }
std::string recipe() { return test::source("recipes/grasp/run.sh"); }
double word_accuracy(const std::string& file) {
  return grasp::parse_word_results(test::slurp(file), file).accuracy;
}
}  // namespace

TEST(Recipe, QuickRunReachesStatedAccuracy) {
  test::TempDir dir;
  auto r = test::run("TOOLS=" + tools_dir() + " " + recipe() + " --quick --out run", dir.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  for (const char* s : {"Table 2", "Table 3", "Segmentation study", "Confusion matrix", "report.html"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  // Stated accuracy of the reduced run (7 + 7 demonstrations per user, so
  // one training example per grasp and user; 3 HERest iterations): the
  // multi-user 33-dim system reaches at least 72 % word accuracy (76.1 %
  // measured), the 16-dim one at least 60 % (75.2 %), each single-user
  // system, trained on one example per grasp, at least 30 % (62-72 %).
  EXPECT_GE(word_accuracy(dir / "run/multi33/results.txt"), 72.0);
  EXPECT_GE(word_accuracy(dir / "run/multi16/results.txt"), 60.0);
  for (const char* u : {"u1", "u2", "u3", "u4"})
    EXPECT_GE(word_accuracy(dir / ("run/single_" + std::string(u) + "/results.txt")), 30.0) << u;
  for (const char* f : {"run/report/report.html", "run/report/confusion.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // The best of five transcriptions is at least as good as the best one;
  // every test demonstration has its lattice.
  EXPECT_NE(r.out.find("(best of 5, HResults -d 5)"), std::string::npos) << r.out;
  EXPECT_GE(word_accuracy(dir / "run/logs/multi33.hresults_nbest.log"),
            word_accuracy(dir / "run/multi33/results.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "run/multi33/lattices/u1_test_001.lat"));
}

TEST(Recipe, FailingStepStopsWithItsName) {
  test::TempDir dir;
  // The real tools, except an HCompV that fails.
  std::filesystem::create_directory(dir / "tools");
  for (const auto& e : std::filesystem::directory_iterator(tools_dir()))
    std::filesystem::create_symlink(e.path(), dir / ("tools/" + e.path().filename().string()));
  std::filesystem::remove(dir / "tools/HCompV");
  test::spit(dir / "tools/HCompV", "#!/bin/sh\necho 'HCompV: broken on purpose' >&2\nexit 1\n");
  std::filesystem::permissions(dir / "tools/HCompV", std::filesystem::perms::owner_all);
  auto r = test::run("TOOLS=" + (dir / "tools") + " " + recipe() + " --demos 1 --out run", dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("step failed: HCompV"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("broken on purpose"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "run/report/report.html"));

  r = test::run("TOOLS=" + (dir / "none") + " " + recipe() + " --out run2", dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("GSim not found"), std::string::npos) << r.err;
  r = test::run(recipe() + " --bogus", dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("unknown option --bogus"), std::string::npos) << r.err;
}
