#include "hmmdefs/train/codebook_builder.h"

#include "hmmdefs/train/segment_outp.h"

namespace ghtk {
namespace {

std::vector<float> inverse_full_cov(const std::vector<const float*>& items, int w,
                                    const std::vector<float>& mean) {
  std::vector<double> xs(size_t(w) * (w + 1) / 2, 0.0);
  for (const float* v : items)
    for (int j = 0; j < w; ++j)
      for (int k = 0; k <= j; ++k) {
        const double x = float(v[j] - mean[j]), y = float(v[k] - mean[k]);
        xs[size_t(j) * (j + 1) / 2 + k] += x * y;
      }
  TriMat t;
  t.n = w;
  t.v.resize(xs.size());
  const double n = double(items.size());
  for (size_t k = 0; k < xs.size(); ++k) t.v[k] = float(xs[k] / n);
  cov_invert(t);
  return t.v;
}

std::vector<float> inverse_variances(const std::vector<const float*>& items, int w,
                                     const std::vector<float>& mean) {
  std::vector<double> sq(w, 0.0);
  for (const float* v : items)
    for (int j = 0; j < w; ++j) {
      const double x = float(v[j] - mean[j]);
      sq[j] += x * x;
    }
  std::vector<float> iv(w);
  for (int j = 0; j < w; ++j) iv[j] = float(double(items.size()) / sq[j]);
  return iv;
}

ClusterSetup cluster_setup(const CodebookSpec& spec, const GlobalStats& g) {
  ClusterSetup s;
  s.opt = spec.cluster;
  switch (spec.metric) {
    case VqMetric::Euclid:
      s.metric.kind = ClusterMetric::Euclid;
      s.cov = ClusterCov::None;
      break;
    case VqMetric::InvDiag:
      s.metric.kind = ClusterMetric::InvDiag;
      s.cov = ClusterCov::InvDiag;
      break;
    case VqMetric::Full:
      s.metric.kind = ClusterMetric::Full;
      s.cov = ClusterCov::Full;
      break;
  }
  s.metric.cov = g.cov;
  return s;
}

VqNode make_node(const Cluster& c, int vqidx, const CodebookSpec& spec, const GlobalStats& g) {
  VqNode n;
  n.vqidx = vqidx;
  n.mean = c.mean;
  if (spec.metric != VqMetric::Euclid)
    n.cov = spec.global_cov ? g.cov : spec.metric == VqMetric::Full ? c.inv : c.var;
  n.gconst = vq_gconst(n, spec.metric);
  return n;
}

}  // namespace

GlobalStats global_stats(const std::vector<const float*>& items, int w, VqMetric metric) {
  GlobalStats g;
  std::vector<double> sum(w, 0.0);
  for (const float* v : items)
    for (int j = 0; j < w; ++j) sum[j] += v[j];
  g.mean.resize(w);
  for (int j = 0; j < w; ++j) g.mean[j] = float(sum[j] / double(items.size()));
  if (metric == VqMetric::InvDiag) g.cov = inverse_variances(items, w, g.mean);
  if (metric == VqMetric::Full) g.cov = inverse_full_cov(items, w, g.mean);
  return g;
}

std::vector<Cluster> cluster_stream(const std::vector<const float*>& items, int width, int size,
                                    const CodebookSpec& spec, const GlobalStats& g) {
  const ClusterSetup setup = cluster_setup(spec, g);
  return spec.tree == VqTree::Linear ? flat_cluster(items, width, size, setup)
                                     : tree_cluster(items, width, size, setup);
}

VqStream codebook_stream(const std::vector<Cluster>& cl, int width, const CodebookSpec& spec,
                         const GlobalStats& g) {
  VqStream st;
  st.width = width;
  const int n = int(cl.size());
  if (spec.tree == VqTree::Linear) {
    // HQuant lists the clusters last first: entry k is cluster n - k.
    for (int k = 0; k < n; ++k) {
      st.nodes.push_back(make_node(cl[n - 1 - k], n - k, spec, g));
      st.nodes.back().right = k + 1 < n ? k + 1 : -1;
    }
    return st;
  }
  // Heap order: node h (0-based) has daughters 2h+1 and 2h+2; the last
  // (n+1)/2 nodes are the leaves, symbols 1, 2, ...
  const int inner = n / 2;
  for (int h = 0; h < n; ++h) {
    st.nodes.push_back(make_node(cl[h], h >= inner ? h - inner + 1 : 0, spec, g));
    if (h < inner) {
      st.nodes.back().left = 2 * h + 1;
      st.nodes.back().right = 2 * h + 2;
    }
  }
  return st;
}

}  // namespace ghtk
