// HVite -R: recognition of a frame stream on stdin, words printed as they
// become final; the words and scores are those of HTK's rec.mlf.
#include <gtest/gtest.h>

#include <string>

#include "htkio/base/config.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"
#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

std::string hvite_stream(const std::string& fmt, const std::string& input, const TempDir& tmp,
                         ghtk::test::RunResult* res = nullptr, const std::string& opts = "") {
  std::string h = golden("htk");
  RunResult r = run(tool("HVite") + " -R " + fmt + " -t 3000 " + opts + " -C " + h + "/config -H " + h +
                        "/hmm10/hmmdefs -w " + h + "/grasp.slf " + h + "/dict " + h +
                        "/models.lst < " + input,
                    tmp.path());
  if (res) *res = r;
  return r.out;
}

// The labels of one rec.mlf entry, then ".".
std::string rec_entry(const std::string& name) {
  std::string rec = slurp(golden("htk/rec.mlf"));
  std::string head = "\"corpus/data/" + name + ".rec\"\n";
  size_t at = rec.find(head) + head.size();
  return rec.substr(at, rec.find("\n.\n", at) + 3 - at);
}

}  // namespace

TEST(Stream, HtkParameterDataOnStdin) {
  TempDir tmp;
  EXPECT_EQ(hvite_stream("htk", golden("corpus/data/u1_test_002.usr"), tmp),
            rec_entry("u1_test_002"));
}

TEST(Stream, TextRowsOnStdin) {
  TempDir tmp;
  ghtk::Config cfg;
  ghtk::Observations o = ghtk::read_observations(golden("corpus/data/u2_test_003.usr"), cfg);
  std::string text;
  for (int t = 0; t < o.frames(); ++t) {
    for (int d = 0; d < o.dim(); ++d) text += ghtk::strf("%.9g ", o.data(t, d));
    text += "\n";
  }
  spit(tmp / "rows.txt", text);
  EXPECT_EQ(hvite_stream("text", tmp / "rows.txt", tmp), rec_entry("u2_test_003"));
}

TEST(Stream, BadInputIsAnError) {
  TempDir tmp;
  spit(tmp / "bad.txt", "1 2 3\n");
  RunResult r;
  hvite_stream("text", tmp / "bad.txt", tmp, &r);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("line 1 has 3 values but the models expect 33"), std::string::npos)
      << r.err;
  hvite_stream("wav", tmp / "bad.txt", tmp, &r);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("stream format must be htk or text"), std::string::npos) << r.err;
  // The stream gives the 1-best as it goes: no N-best lists.
  hvite_stream("htk", golden("corpus/data/u1_test_002.usr"), tmp, &r, "-n 4 2");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3230]  HVite: streaming (-R) gives the 1-best only, not with -n"),
            std::string::npos)
      << r.err;
}
