// HTK's top-down vector clustering (HTrain's FlatCluster and TreeCluster).
// Flat: start from one cluster, repeatedly split the cluster with the
// highest average distortion by perturbing its centre (+-1 %), and
// reallocate all vectors until the total distortion stops falling; a
// cluster left with fewer than min_size vectors is refilled by splitting
// the fullest one (HInit uses this for mixtures, HQuant for linear
// codebooks). Tree: split every leaf of each level in two, its vectors
// going to the nearer perturbed centre, giving 2nc-1 clusters in heap order
// (cluster i's daughters are 2i and 2i+1). Distances are Euclidean or
// Mahalanobis with one global covariance. Single precision where HTK's is.
#pragma once
#include <vector>

namespace ghtk {

struct ClusterOptions {
  int max_iter = 10;  // HTRAIN: MAXCLUSTITER
  int min_size = 3;   // HTRAIN: MINCLUSTSIZE
};

// The covariance each cluster gets (HTK's clusck).
enum class ClusterCov {
  None,
  Diag,      // var: variances
  InvDiag,   // var: inverse variances
  Full,      // var: variances, and inv: the inverse full covariance
};

// The distance of the clustering (HTK's distck and distcov).
struct ClusterMetric {
  enum Kind { Euclid, InvDiag, Full } kind = Euclid;
  // InvDiag: inverse variances; Full: inverse covariance, lower triangle
  // packed by rows.
  std::vector<float> cov;
};

struct ClusterSetup {
  ClusterOptions opt;
  ClusterMetric metric;
  ClusterCov cov = ClusterCov::Diag;
};

struct Cluster {
  int size = 0;
  std::vector<float> mean;
  std::vector<float> var;   // by ClusterCov
  std::vector<float> inv;   // Full: inverse covariance, packed lower triangle
  float ave_cost = 0.0f;
};

// Clusters `items` (each a pointer to dim floats) into nc clusters. Throws
// HtkError 7120 when there are fewer items than clusters or a cluster
// cannot be filled, 5220 for a covariance that cannot be inverted.
std::vector<Cluster> flat_cluster(const std::vector<const float*>& items, int dim, int nc,
                                  const ClusterSetup& setup);
// HInit's use: Euclidean, variances (and with full the inverse covariance).
std::vector<Cluster> flat_cluster(const std::vector<const float*>& items, int dim, int nc,
                                  const ClusterOptions& opt = {}, bool full = false);
// The 2nc-1 clusters of the tree, root first. Also HtkError 7172 when nc
// is not a power of 2, 7120 when a split leaves a daughter empty.
std::vector<Cluster> tree_cluster(const std::vector<const float*>& items, int dim, int nc,
                                  const ClusterSetup& setup);

}  // namespace ghtk
