// HTK's tree clustering (TreeCluster) on hand-computed 1-D data, and its
// errors; the flat clustering is checked through HInit and HQuant's
// golden runs.
#include <gtest/gtest.h>

#include "hmmdefs/train/vector_cluster.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

std::vector<const float*> pointers(const std::vector<float>& v) {
  std::vector<const float*> p;
  for (const float& x : v) p.push_back(&x);
  return p;
}

}  // namespace

TEST(TreeCluster, SplitsToTheNearerPerturbedCentre) {
  // Root 5.5, perturbed to 5.555 (left) and 5.445 (right): 0 and 1 go
  // right, 10 and 11 left.
  const std::vector<float> v = {0.0f, 1.0f, 10.0f, 11.0f};
  ClusterSetup s;
  s.cov = ClusterCov::InvDiag;
  const std::vector<Cluster> cl = tree_cluster(pointers(v), 1, 2, s);
  ASSERT_EQ(cl.size(), 3u);
  EXPECT_FLOAT_EQ(cl[0].mean[0], 5.5f);
  EXPECT_FLOAT_EQ(cl[1].mean[0], 10.5f);
  EXPECT_FLOAT_EQ(cl[2].mean[0], 0.5f);
  EXPECT_EQ(cl[1].size, 2);
  EXPECT_FLOAT_EQ(cl[1].var[0], 4.0f);  // inverse of the variance 0.25
  EXPECT_FLOAT_EQ(cl[0].var[0], float(4.0 / 101.0));
}

TEST(TreeCluster, Errors) {
  const std::vector<float> zeros(4, 0.0f);
  ClusterSetup s;
  HtkError e = expect_htk_error([&] { tree_cluster(pointers(zeros), 1, 6, s); });
  EXPECT_EQ(e.code(), 7120);  // fewer items than clusters comes first
  const std::vector<float> many(12, 0.0f);
  e = expect_htk_error([&] { tree_cluster(pointers(many), 1, 6, s); });
  EXPECT_EQ(e.code(), 7172);
  EXPECT_STREQ(e.what(), "NumTreeNodes: nc 6 not a power of 2");
  // Equal distances send every vector to the second daughter.
  e = expect_htk_error([&] { tree_cluster(pointers(zeros), 1, 2, s); });
  EXPECT_EQ(e.code(), 7120);
  EXPECT_STREQ(e.what(), "SplitVectors: empty cluster 1[4] ->2[0] + 3[4]");
}
