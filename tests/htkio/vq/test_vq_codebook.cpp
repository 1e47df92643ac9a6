// VQ codebooks: HTK's files read and written back byte for byte, the
// lookup on hand-made tables, and the reader's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "htkio/base/error.h"
#include "htkio/vq/vq_codebook.h"
#include "htkio/vq/vq_codebook_file.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

std::string htk_codebook(const std::string& name) {
  return slurp(source("tests/golden/hquant/htk/" + name + "/" + name + ".cb"));
}

// Two 1-D nodes (means 0 and 10) as a linear list or as the leaves of a
// tree under a root at 5.
VqCodebook line_table(VqTree tree) {
  VqCodebook cb;
  cb.tree = tree;
  VqStream s;
  s.width = 1;
  VqNode a, b;
  a.mean = {0.0f};
  a.vqidx = 1;
  b.mean = {10.0f};
  b.vqidx = 2;
  if (tree == VqTree::Linear) {
    a.right = 1;
    s.nodes = {a, b};
  } else {
    VqNode root;
    root.mean = {5.0f};
    root.left = 1;
    root.right = 2;
    s.nodes = {root, a, b};
  }
  cb.streams = {s};
  return cb;
}

}  // namespace

TEST(VqCodebook, HtkFilesRoundTripByteForByte) {
  for (const char* name : {"lin_d_s1", "tree_d_s3", "lin_f", "tree_e", "lin_w"}) {
    const std::string text = htk_codebook(name);
    const VqCodebook cb = parse_vq_codebook(text, name, 0);
    EXPECT_EQ(format_vq_codebook(cb), text) << name;
  }
}

TEST(VqCodebook, NodesAreRenumberedDepthFirst) {
  // Ids 1 (root), 3 and 5, the right daughter listed first: written back
  // as 1, 2, 3 with the left daughter second.
  VqCodebook cb = parse_vq_codebook("9 1 5 3 1 1 \n1 0 1 3 5\n 5.0\n\n1 2 5 0 0\n 10\n\n"
                                    "1 1 3 0 0\n 0\n\n", "t", 9);
  EXPECT_EQ(format_vq_codebook(cb),
            "9 1 5 3 1 1 \n1 0 1 2 3\n 5.000000e+00\n\n1 1 2 0 0\n 0.000000e+00\n\n"
            "1 2 3 0 0\n 1.000000e+01\n\n");
}

TEST(VqCodebook, LinearScanFindsNearestAndTreeDescends) {
  const VqCodebook lin = line_table(VqTree::Linear);
  const float x1 = 4.0f, x2 = 6.0f, mid = 5.0f;
  EXPECT_EQ(vq_index(lin, 0, &x1, 1), 1);
  EXPECT_EQ(vq_index(lin, 0, &x2, 1), 2);
  EXPECT_EQ(vq_index(lin, 0, &mid, 1), 1);  // a tie keeps the earlier node
  const VqCodebook tree = line_table(VqTree::Binary);
  EXPECT_EQ(vq_index(tree, 0, &x1, 1), 1);
  EXPECT_EQ(vq_index(tree, 0, &x2, 1), 2);
  EXPECT_EQ(vq_index(tree, 0, &mid, 1), 1);  // right only when strictly nearer
}

TEST(VqCodebook, InvDiagScoreAddsGConst) {
  VqNode n;
  n.mean = {1.0f, 2.0f};
  n.cov = {4.0f, 0.25f};
  n.gconst = vq_gconst(n, VqMetric::InvDiag);
  // 2 log(2 pi) - log 4 - log 0.25 = 2 log(2 pi)
  EXPECT_FLOAT_EQ(n.gconst, float(2 * std::log(6.28318530717959)));
  const float v[2] = {2.0f, 4.0f};
  EXPECT_FLOAT_EQ(vq_score(n, v, 2, VqMetric::InvDiag), n.gconst + 4.0f + 1.0f);
}

TEST(VqCodebook, LookupErrorsAsGetVQ) {
  const VqCodebook lin = line_table(VqTree::Linear);
  const float v[2] = {0.0f, 0.0f};
  HtkError e = expect_htk_error([&] { vq_index(lin, 0, v, 2); });
  EXPECT_EQ(e.code(), 6174);
  EXPECT_STREQ(e.what(), "GetVQ: stream 1 width incompatible");
  e = expect_htk_error([&] { vq_index(lin, 1, v, 1); });
  EXPECT_STREQ(e.what(), "GetVQ: null tree in stream 2");
}

TEST(VqCodebook, ReaderErrors) {
  struct Case {
    std::string text;
    int code;
    std::string message;
  } cases[] = {
      {"", 6150, "GetVal: cant read magic number at line 1/col 1/char 0 in t"},
      {"9 0 5 1 1 1 \n2 1 1 0 0\n 0\n", 6151, "GetVal: stream index out of range at line 2/col 2/char 14 in t"},
      {"9 0 5 1 1 1 \n1 1 2 0 0\n 0\n", 6173, "SortEntries: cannot find node 1"},
      {"9 0 5 0 1 1 \n", 6151, "GetVal: number of nodes out of range at line 1/col 8/char 7 in t"},
      {"9 0 5 1 5 1 \n", 6151, "GetVal: number of streams out of range at line 1/col 10/char 9 in t"},
  };
  for (const Case& c : cases) {
    const HtkError e = expect_htk_error([&] { parse_vq_codebook(c.text, "t", 0); });
    EXPECT_EQ(e.code(), c.code) << c.text;
    EXPECT_EQ(std::string(e.what()), c.message) << c.text;
  }
  const HtkError e = expect_htk_error([&] { parse_vq_codebook("9 0 5 1 1 1 \n", "t", 7); });
  EXPECT_EQ(std::string(e.what()), "LoadVQTab: t has magic=9 but reqd magic=7");
  const HtkError f = expect_htk_error([&] { read_vq_codebook("/nonexistent/x.cb", 0); });
  EXPECT_EQ(f.code(), 6110);
}
