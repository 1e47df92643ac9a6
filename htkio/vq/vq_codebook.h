// A vector quantiser codebook (HTK's VQ table, HVQ): per stream a linear
// list or a binary tree of nodes, each a mean with, for the Mahalanobis
// metrics, an inverse diagonal variance or inverse full covariance.
// Quantising a vector scans the list for the nearest node, or descends
// the tree choosing the nearer daughter, in HTK's float arithmetic.
#pragma once
#include <vector>

namespace ghtk {

enum class VqTree { Linear = 0, Binary = 1 };
// HTK's CovKind numbers as the file stores them.
enum class VqMetric { InvDiag = 1, Full = 2, Euclid = 5 };

struct VqNode {
  int vqidx = 0;             // the symbol (0 for a tree's inner nodes)
  std::vector<float> mean;
  // InvDiag: inverse variances; Full: inverse covariance, lower triangle
  // packed by rows ((i,j), j <= i, at i*(i+1)/2 + j); Euclid: empty.
  std::vector<float> cov;
  float gconst = 0.0f;       // log det term added to every score
  int left = -1, right = -1; // daughters (linear: the next node is right)
};

// One stream's nodes, the root (or the head of the list) first.
struct VqStream {
  int width = 0;
  std::vector<VqNode> nodes;
};

struct VqCodebook {
  int magic = 0;  // usually the parameter kind of the data it was built on
  VqTree tree = VqTree::Linear;
  VqMetric metric = VqMetric::Euclid;
  std::vector<VqStream> streams;
  int num_nodes() const;
};

// HVQ's gConst of a node: n log(2 pi) - log det of the inverse covariance
// (0 for Euclid). Throws HtkError 5220 for a full covariance that is not
// positive definite.
float vq_gconst(const VqNode& n, VqMetric metric);
// The distance score of v (width floats) from node n, smallest best.
float vq_score(const VqNode& n, const float* v, int width, VqMetric metric);
// The symbol of v (width floats) for stream s (0-based), as HVQ's GetVQ.
// HtkError 6174 when the codebook has no stream s or another width.
int vq_index(const VqCodebook& cb, int s, const float* v, int width);

}  // namespace ghtk
