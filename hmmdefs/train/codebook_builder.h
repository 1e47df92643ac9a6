// Building a VQ codebook stream from training vectors, as HQuant does: the
// global mean and (for the Mahalanobis metrics) inverse covariance of the
// vectors, clustering with that metric (flat for a linear codebook, binary
// tree splits for a tree codebook), and one node per cluster carrying the
// cluster's own inverse covariance (or, with global_cov, the global one).
#pragma once
#include <vector>

#include "hmmdefs/train/vector_cluster.h"
#include "htkio/vq/vq_codebook.h"

namespace ghtk {

struct CodebookSpec {
  VqTree tree = VqTree::Linear;          // -t: Binary
  VqMetric metric = VqMetric::Euclid;    // -d: InvDiag, -f: Full
  bool global_cov = false;               // -g
  ClusterOptions cluster;                // HTRAIN: MAXCLUSTITER, MINCLUSTSIZE
};

// HTrain's SequenceMean and SequenceCov for the metric: the mean, and the
// inverse variances (InvDiag) or packed inverse covariance (Full; HtkError
// 5220 when singular); no covariance for Euclid.
struct GlobalStats {
  std::vector<float> mean, cov;
};
GlobalStats global_stats(const std::vector<const float*>& items, int width, VqMetric metric);

// The clusters of one stream of `size` entries: flat, or the 2 size - 1
// of the tree (size a power of 2) in heap order. The clustering's
// HtkErrors (7120, 7172, 5220) pass through.
std::vector<Cluster> cluster_stream(const std::vector<const float*>& items, int width, int size,
                                    const CodebookSpec& spec, const GlobalStats& global);
// The codebook stream of those clusters.
VqStream codebook_stream(const std::vector<Cluster>& clusters, int width,
                         const CodebookSpec& spec, const GlobalStats& global);

}  // namespace ghtk
