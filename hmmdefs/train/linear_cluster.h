// HTK's linear (flat) vector clustering, as HInit uses it to split the
// frames of a state among its mixture components after the uniform
// segmentation: start from one cluster, repeatedly split the cluster with
// the highest average distortion by perturbing its centre (+-1 %), and
// reallocate all vectors (Euclidean distance) until the total distortion
// stops falling; a cluster left with fewer than min_size vectors is
// refilled by splitting the fullest one. Single precision where HTK's is.
#pragma once
#include <vector>

namespace ghtk {

struct ClusterOptions {
  int max_iter = 10;  // HTRAIN: MAXCLUSTITER
  int min_size = 3;   // HTRAIN: MINCLUSTSIZE
};

struct Cluster {
  int size = 0;
  std::vector<float> mean;
  std::vector<float> var;   // diagonal covariance about the mean
  std::vector<float> inv;   // full: inverse covariance, packed lower triangle
  float ave_cost = 0.0f;
};

// Clusters `items` (each a pointer to dim floats) into nc clusters; with
// full, each cluster also gets its inverse full covariance (HTK FULLC).
// Throws HtkError 7120 when there are fewer items than clusters or a
// cluster cannot be filled.
std::vector<Cluster> flat_cluster(const std::vector<const float*>& items, int dim, int nc,
                                  const ClusterOptions& opt = {}, bool full = false);

}  // namespace ghtk
