// HERest -p with HTK's accumulator files: -p 0 merges files written by HTK
// 3.4.1 (tests/golden/hacc) into the golden hmm3, and with ACCFORMAT = HTK
// our -p N files have HTK's layout and values, in binary and in text.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

// An HTK binary accumulator file, walked without knowing the models:
// name line, example count, then 32-bit values up to the marker.
struct AccFile {
  std::vector<std::string> names;
  std::vector<int32_t> examples;
  std::vector<std::vector<float>> values;
  float log_prob = 0;
  int32_t frames = 0;
};

uint32_t be32(const std::string& b, size_t p) {
  uint32_t u = 0;
  for (int i = 0; i < 4; ++i) u = (u << 8) | static_cast<unsigned char>(b.at(p + i));
  return u;
}

AccFile walk(const std::string& b) {
  AccFile f;
  size_t p = 0;
  while (p < b.size() && b[p] == '"') {
    const size_t e = b.find("\"\n", p + 1);
    f.names.push_back(b.substr(p + 1, e - p - 1));
    p = e + 2;
    f.examples.push_back(static_cast<int32_t>(be32(b, p)));
    p += 4;
    f.values.emplace_back();
    for (uint32_t u; (u = be32(b, p)) != 123456u; p += 4) {
      float x;
      std::memcpy(&x, &u, 4);
      f.values.back().push_back(x);
    }
    p += 4;
  }
  EXPECT_EQ(b.size(), p + 8) << "the totals should close the file";
  const uint32_t lp = be32(b, p);
  std::memcpy(&f.log_prob, &lp, 4);
  f.frames = static_cast<int32_t>(be32(b, p + 4));
  return f;
}

std::string hacc(const std::string& name) { return source("tests/golden/hacc/" + name); }

struct AccDir {
  TempDir d;
  AccDir() {
    setup_recipe_dir(d);
    run("head -5 train.scp > s1.scp && tail -n +6 train.scp > s2.scp && mkdir acc out", d.path());
    spit(d / "htk.cfg", "HEREST: ACCFORMAT = HTK\n");
  }
  // Our HERest from the golden hmm2; files: data or accumulator files.
  RunResult herest(const std::string& opts, const std::string& files = "") const {
    return run(tool("HERest") + " -T 1 -C config -I corpus/ref.mlf -t 250 150 1000 -m 1 " + opts +
                   " -H " + golden("htk/hmm2/hmmdefs") + " models.lst " + files,
               d.path());
  }
  // Our -p 1 and -p 2 over s1/s2 with extra config files.
  void shards(const std::string& cfgs) const {
    for (int p = 1; p <= 2; ++p) {
      RunResult r = herest(cfgs + " -p " + std::to_string(p) + " -S s" + std::to_string(p) +
                           ".scp -M acc");
      ASSERT_EQ(r.status, 0) << r.err;
    }
  }
  void expect_golden_hmm3(const std::string& dir) const {
    HmmSet ours = load_mmf(d / (dir + "/hmmdefs"), d / "models.lst");
    HmmSet htk = load_mmf(golden("htk/hmm3/hmmdefs"), d / "models.lst");
    EXPECT_EQ(compare_sets(ours, htk, 1e-4, 1e-6), 0);
  }
};

}  // namespace

TEST(HERestHtkAccs, MergesHtksFilesIntoGoldenHmm3) {
  AccDir a;
  RunResult r = a.herest("-p 0 -M out", hacc("HER1.acc") + " " + hacc("HER2.acc"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("average log prob per frame = 7.479827e+01"), std::string::npos) << r.out;
  a.expect_golden_hmm3("out");
}

TEST(HERestHtkAccs, WritesHtksLayoutAndValues) {
  AccDir a;
  a.shards("-C htk.cfg");
  for (const char* f : {"HER1.acc", "HER2.acc"}) {
    AccFile ours = walk(slurp(a.d / (std::string("acc/") + f)));
    AccFile htk = walk(slurp(hacc(f)));
    EXPECT_EQ(ours.names, htk.names);
    EXPECT_EQ(ours.examples, htk.examples);
    ASSERT_EQ(ours.values.size(), htk.values.size());
    int bad = 0;
    for (size_t m = 0; m < htk.values.size(); ++m) {
      ASSERT_EQ(ours.values[m].size(), htk.values[m].size()) << htk.names[m];
      for (size_t i = 0; i < htk.values[m].size(); ++i)
        if (!close_rel(ours.values[m][i], htk.values[m][i], 1e-3, 1e-4) && ++bad < 10)
          ADD_FAILURE() << f << " " << htk.names[m] << "[" << i << "]: " << ours.values[m][i]
                        << " vs " << htk.values[m][i];
    }
    EXPECT_EQ(ours.frames, htk.frames);
    EXPECT_TRUE(close_rel(ours.log_prob, htk.log_prob, 1e-6, 0));
  }
  // HTK's files and ours merge with each other.
  RunResult r = a.herest("-p 0 -M out", "acc/HER1.acc " + hacc("HER2.acc"));
  ASSERT_EQ(r.status, 0) << r.err;
  a.expect_golden_hmm3("out");
}

TEST(HERestHtkAccs, TextFilesRoundTrip) {
  AccDir a;
  spit(a.d / "text.cfg", "BINARYACCFORMAT = F\n");
  a.shards("-C htk.cfg -C text.cfg");
  const std::string text = slurp(a.d / "acc/HER1.acc");
  EXPECT_EQ(text.substr(0, 8), "\"PE\"\n 1 ");  // HTK's first model, then its examples
  EXPECT_NE(text.find("\n 123456\n"), std::string::npos);
  RunResult r = a.herest("-C text.cfg -p 0 -M out", "acc/HER1.acc acc/HER2.acc");
  ASSERT_EQ(r.status, 0) << r.err;
  a.expect_golden_hmm3("out");
}

TEST(HERestHtkAccs, FilesOfOtherModelsOrDamagedAreErrors) {
  AccDir a;
  // A model list in which the first model of the file is missing.
  run("grep -v '^PE$' models.lst > fewer.lst", a.d.path());
  RunResult r = run(tool("HERest") + " -C config -m 1 -p 0 -H " + golden("htk/hmm2/hmmdefs") +
                        " -M out fewer.lst " + hacc("HER1.acc"),
                    a.d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7150]  CheckPName: expected"), std::string::npos) << r.err;
  spit(a.d / "short.acc", slurp(hacc("HER1.acc")).substr(0, 20000));
  r = a.herest("-p 0 -M out", "short.acc");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7350]  LoadAccs: short.acc:"), std::string::npos) << r.err;
  // Read as if means were not updated: the blocks fall out of step and the
  // marker is not where HTK expects it.
  r = a.herest("-u tvw -p 0 -M out", hacc("HER1.acc"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7150]  CheckMarker: Marker Expected in Dump File"),
            std::string::npos)
      << r.err;
  // Bytes after the closing totals.
  spit(a.d / "long.acc", slurp(hacc("HER1.acc")) + "extra");
  r = a.herest("-p 0 -M out", "long.acc");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("LoadAccs: long.acc: unexpected data after the totals"), std::string::npos)
      << r.err;
  // A text file with a word where a number belongs, and a name without
  // its closing quote.
  spit(a.d / "text.cfg", "BINARYACCFORMAT = F\n");
  spit(a.d / "word.acc", "\"PE\"\n one\n");
  r = a.herest("-C text.cfg -p 0 -M out", "word.acc");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("LoadAccs: word.acc: integer expected"), std::string::npos) << r.err;
  spit(a.d / "open.acc", "\"PE");
  r = a.herest("-p 0 -M out", "open.acc");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("LoadAccs: open.acc: unterminated model name"), std::string::npos) << r.err;
  spit(a.d / "eol.acc", "\"PE\" 1");
  r = a.herest("-p 0 -M out", "eol.acc");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7150]  CheckPName: Cant find EOL in eol.acc"), std::string::npos)
      << r.err;
  // Something else where the second model's name belongs.
  const std::string one = slurp(hacc("HER1.acc"));
  const size_t marker = one.find(std::string("\x00\x01\xe2\x40", 4));
  ASSERT_NE(marker, std::string::npos);
  spit(a.d / "junk.acc", one.substr(0, marker + 4) + "junk");
  r = a.herest("-p 0 -M out", "junk.acc");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("LoadAccs: junk.acc: model name expected"), std::string::npos) << r.err;
  spit(a.d / "bad.cfg", "HEREST: ACCFORMAT = FLOAT\n");
  r = a.herest("-C bad.cfg -p 1 -S s1.scp -M acc");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+2319]  HERest: ACCFORMAT must be HTK or EXACT"), std::string::npos)
      << r.err;
  EXPECT_EQ(run("ls acc out", a.d.path()).out, "acc:\n\nout:\n");
}
