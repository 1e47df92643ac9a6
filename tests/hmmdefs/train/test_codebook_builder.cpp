// Codebook streams from hand-computed clusterings of 1-D data: HQuant's
// order of linear entries (last cluster first), tree symbols on the
// leaves, the global statistics and -g's global covariance.
#include <gtest/gtest.h>

#include "hmmdefs/train/codebook_builder.h"

using namespace ghtk;

namespace {

const std::vector<float> kData = {0.0f, 1.0f, 10.0f, 11.0f};

std::vector<const float*> items() {
  std::vector<const float*> p;
  for (const float& x : kData) p.push_back(&x);
  return p;
}

}  // namespace

TEST(CodebookBuilder, GlobalStatsAreMeanAndInverseVariance) {
  const GlobalStats g = global_stats(items(), 1, VqMetric::InvDiag);
  EXPECT_FLOAT_EQ(g.mean[0], 5.5f);
  EXPECT_FLOAT_EQ(g.cov[0], float(4.0 / 101.0));
  EXPECT_TRUE(global_stats(items(), 1, VqMetric::Euclid).cov.empty());
}

TEST(CodebookBuilder, LinearListsTheLastClusterFirst) {
  CodebookSpec spec;
  spec.cluster.min_size = 1;  // HTK's default 3 would refuse clusters of 2
  const GlobalStats g = global_stats(items(), 1, spec.metric);
  const std::vector<Cluster> cl = cluster_stream(items(), 1, 2, spec, g);
  // The split moves the first centre up: cluster 1 takes 10 and 11.
  ASSERT_EQ(cl.size(), 2u);
  EXPECT_FLOAT_EQ(cl[0].mean[0], 10.5f);
  const VqStream st = codebook_stream(cl, 1, spec, g);
  ASSERT_EQ(st.nodes.size(), 2u);
  EXPECT_EQ(st.nodes[0].vqidx, 2);
  EXPECT_FLOAT_EQ(st.nodes[0].mean[0], 0.5f);
  EXPECT_EQ(st.nodes[0].right, 1);
  EXPECT_EQ(st.nodes[1].vqidx, 1);
  EXPECT_EQ(st.nodes[1].right, -1);
}

TEST(CodebookBuilder, TreeLeavesCarrySymbolsAndGlobalCovariance) {
  CodebookSpec spec;
  spec.tree = VqTree::Binary;
  spec.metric = VqMetric::InvDiag;
  spec.global_cov = true;
  const GlobalStats g = global_stats(items(), 1, spec.metric);
  const VqStream st = codebook_stream(cluster_stream(items(), 1, 2, spec, g), 1, spec, g);
  ASSERT_EQ(st.nodes.size(), 3u);
  EXPECT_EQ(st.nodes[0].vqidx, 0);
  EXPECT_EQ(st.nodes[0].left, 1);
  EXPECT_EQ(st.nodes[0].right, 2);
  EXPECT_EQ(st.nodes[1].vqidx, 1);
  EXPECT_EQ(st.nodes[2].vqidx, 2);
  for (const VqNode& n : st.nodes) EXPECT_EQ(n.cov, g.cov);
  EXPECT_FLOAT_EQ(st.nodes[1].mean[0], 10.5f);
}
