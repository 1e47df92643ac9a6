#include "htkio/vq/vq_codebook.h"

#include <cmath>

#include "htkio/base/choleski.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

constexpr double kTwoPi = 6.28318530717959;  // HTK's TPI

// HTK's CovDet of the packed symmetric matrix c.
float packed_log_det(const std::vector<float>& c, int n) {
  std::vector<double> L;
  if (!choleski(c.data(), n, L)) raise(5220, strf("CovDet: [%f ...] not invertible", double(c[0])));
  return choleski_log_det(L, n);
}

float full_score(const VqNode& n, const float* v, int size) {
  std::vector<float> x(size);
  for (int i = 0; i < size; ++i) x[i] = v[i] - n.mean[i];
  float sum = 0.0f;
  for (int i = 1; i < size; ++i) {
    const float* row = n.cov.data() + size_t(i) * (i + 1) / 2;
    for (int j = 0; j < i; ++j) sum += x[i] * x[j] * row[j];
  }
  sum *= 2;
  for (int i = 0; i < size; ++i) sum += x[i] * x[i] * n.cov[size_t(i) * (i + 1) / 2 + i];
  return n.gconst + sum;
}

}  // namespace

int VqCodebook::num_nodes() const {
  int n = 0;
  for (const VqStream& s : streams) n += int(s.nodes.size());
  return n;
}

float vq_gconst(const VqNode& n, VqMetric metric) {
  const int size = int(n.mean.size());
  if (metric == VqMetric::InvDiag) {
    float sum = float(size * std::log(kTwoPi));
    for (float iv : n.cov) sum = float(sum - std::log(double(iv)));
    return sum;
  }
  if (metric == VqMetric::Full) return float(size * std::log(kTwoPi) - packed_log_det(n.cov, size));
  return 0.0f;
}

float vq_score(const VqNode& n, const float* v, int size, VqMetric metric) {
  if (metric == VqMetric::Full) return full_score(n, v, size);
  float sum = 0.0f;
  for (int i = 0; i < size; ++i) {
    const float x = v[i] - n.mean[i];
    sum += metric == VqMetric::InvDiag ? x * x * n.cov[i] : x * x;
  }
  return n.gconst + sum;
}

int vq_index(const VqCodebook& cb, int s, const float* v, int width) {
  if (s >= int(cb.streams.size()) || cb.streams[s].nodes.empty())
    raise(6174, strf("GetVQ: null tree in stream %d", s + 1));
  const VqStream& st = cb.streams[s];
  if (width != st.width) raise(6174, strf("GetVQ: stream %d width incompatible", s + 1));
  const int w = st.width;
  const std::vector<VqNode>& nodes = st.nodes;
  int best = 0;
  if (cb.tree == VqTree::Linear) {
    float best_x = vq_score(nodes[0], v, w, cb.metric);
    for (int n = nodes[0].right; n >= 0; n = nodes[n].right) {
      const float x = vq_score(nodes[n], v, w, cb.metric);
      if (x < best_x) {
        best_x = x;
        best = n;
      }
    }
  } else {
    while (nodes[best].right >= 0) {
      const VqNode& nd = nodes[best];
      const float xr = vq_score(nodes[nd.right], v, w, cb.metric);
      const float xl = vq_score(nodes[nd.left], v, w, cb.metric);
      best = xr < xl ? nd.right : nd.left;
    }
  }
  return nodes[best].vqidx;
}

}  // namespace ghtk
