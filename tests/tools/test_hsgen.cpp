// HSGen end to end: HTK 3.4.1's sentences and statistics for seed 83, and
// the tool's errors.
#include <gtest/gtest.h>

#include "tests/lattice/wordnet/sentence_gen_fixture.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;

namespace {

TEST(HSGenTool, SeededRunAndErrors) {
  auto r = ghtk::test::run(ghtk::test::tool("HSGen") + " -r 83 -n 4 -s -l " +
                           golden("htk/grasp.slf") + " " + golden("htk/dict"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, ghtk::test::kHtkSentencesSeed83);
  ghtk::test::TempDir tmp;
  ghtk::test::spit(tmp / "d", "SIL SIL\n");
  r = ghtk::test::run(ghtk::test::tool("HSGen") + " " + golden("htk/grasp.slf") + " " + tmp / "d");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("not in dict"), std::string::npos) << r.err;
  r = ghtk::test::run(ghtk::test::tool("HSGen") + " -n 0 " + golden("htk/grasp.slf") + " " + tmp / "d");
  EXPECT_NE(r.status, 0);
  r = ghtk::test::run(ghtk::test::tool("HSGen") + " " + tmp / "none.slf " + tmp / "d");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("none.slf"), std::string::npos) << r.err;
}

}  // namespace
