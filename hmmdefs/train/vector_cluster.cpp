#include "hmmdefs/train/vector_cluster.h"

#include <cmath>

#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

// The state both clusterings share (HTrain's cluster set, vector pool and
// map of vectors to clusters); clusters are 0-based here.
class Clusterer {
 public:
  Clusterer(const std::vector<const float*>& items, int dim, int n_clusters,
            const ClusterSetup& s)
      : items_(items), dim_(dim), s_(s), cl_(n_clusters), map_(items.size(), 0) {
    for (Cluster& c : cl_) c.mean.assign(dim, 0.0f);
    cl_[0].size = int(items.size());
    cl_[0].ave_cost = 1.0f;
    centres(0, 0);
  }

  std::vector<Cluster> flat() {
    const int nc = int(cl_.size());
    for (int c = 1; c < nc; ++c) {
      const int b = biggest();
      perturb(b, b, c);
      cur_ = c + 1;
      float old_cost = 1e10f;
      for (int iter = 0;; ++iter) {
        int repair = 0, empty;
        float cost = 0.0f;
        while ((empty = allocate(cost)) >= 0 && ++repair <= cur_) {
          const int f = fullest();
          perturb(f, f, empty);
        }
        if (empty >= 0)
          raise(7120, strf("FlatCluster: Failed to make %d clusters at iter %d", cur_, iter));
        const bool converged = iter >= s_.opt.max_iter || (old_cost - cost) / old_cost < 0.001;
        centres(0, cur_ - 1);
        old_cost = cost;
        if (converged) break;
      }
    }
    for (int n = 0; n < nc; ++n) covariance(n);
    return cl_;
  }

  std::vector<Cluster> tree(int nc) {
    covariance(0);
    for (int first = 0, row = 1; row < nc; first += row, row *= 2)
      for (int i = first; i < first + row; ++i) {
        const int j = 2 * i + 1;  // daughters j, j + 1 (heap order, 0-based)
        perturb(i, j, j + 1);
        split(i, j, j + 1);
        centres(j, j + 1);
        covariance(j);
        covariance(j + 1);
      }
    return cl_;
  }

 private:
  float distance(const float* v, const std::vector<float>& c) const {
    double sum = 0.0;
    const std::vector<float>& ic = s_.metric.cov;
    switch (s_.metric.kind) {
      case ClusterMetric::Euclid:
        for (int i = 0; i < dim_; ++i) {
          const double x = float(v[i] - c[i]);
          sum += x * x;
        }
        break;
      case ClusterMetric::InvDiag:
        for (int i = 0; i < dim_; ++i) {
          const double x = float(v[i] - c[i]);
          sum += x * x * ic[i];
        }
        break;
      case ClusterMetric::Full:
        sum = full_distance(v, c);
        break;
    }
    return float(std::sqrt(sum));
  }

  // HTK's products here are in float, their sum in double.
  double full_distance(const float* v, const std::vector<float>& c) const {
    const std::vector<float>& ic = s_.metric.cov;
    tmp_.resize(dim_);
    for (int i = 0; i < dim_; ++i) tmp_[i] = v[i] - c[i];
    double sum = 0.0;
    for (int i = 1; i < dim_; ++i) {
      const float* row = ic.data() + size_t(i) * (i + 1) / 2;
      for (int j = 0; j < i; ++j) sum += tmp_[i] * tmp_[j] * row[j];
    }
    sum *= 2;
    for (int i = 0; i < dim_; ++i) sum += tmp_[i] * tmp_[i] * ic[size_t(i) * (i + 1) / 2 + i];
    return sum;
  }

  // Index of the first cluster with too few members, or -1.
  int allocate(float& total) {
    total = 0.0f;
    for (int n = 0; n < cur_; ++n) { cl_[n].ave_cost = 0.0f; cl_[n].size = 0; }
    for (size_t i = 0; i < items_.size(); ++i) {
      float best = distance(items_[i], cl_[0].mean);
      int bn = 0;
      for (int n = 1; n < cur_; ++n) {
        const float d = distance(items_[i], cl_[n].mean);
        if (d < best) { best = d; bn = n; }
      }
      total += best;
      cl_[bn].ave_cost += best;
      map_[i] = bn;
      ++cl_[bn].size;
    }
    for (int n = 0; n < cur_; ++n) {
      if (cl_[n].size < s_.opt.min_size) return n;
      cl_[n].ave_cost /= float(cl_[n].size);
    }
    return -1;
  }

  // HTK's SplitVectors: the vectors of n go to the nearer of n1 and n2.
  void split(int n, int n1, int n2) {
    for (size_t i = 0; i < items_.size(); ++i) {
      if (map_[i] != n) continue;
      const float d1 = distance(items_[i], cl_[n1].mean), d2 = distance(items_[i], cl_[n2].mean);
      map_[i] = d1 < d2 ? n1 : n2;
      ++cl_[map_[i]].size;
    }
    if (cl_[n1].size == 0 || cl_[n2].size == 0)
      raise(7120, strf("SplitVectors: empty cluster %d[%d] ->%d[%d] + %d[%d]", n + 1,
                       cl_[n].size, n1 + 1, cl_[n1].size, n2 + 1, cl_[n2].size));
  }

  void centres(int a, int b) {
    for (int n = a; n <= b; ++n) cl_[n].mean.assign(dim_, 0.0f);
    for (size_t i = 0; i < items_.size(); ++i) {
      const int c = map_[i];
      if (c < a || c > b) continue;
      float* m = cl_[c].mean.data();
      for (int j = 0; j < dim_; ++j) m[j] += items_[i][j];
    }
    for (int n = a; n <= b; ++n) {
      const float cs = float(cl_[n].size);
      for (float& m : cl_[n].mean) m /= cs;
    }
  }

  // Cluster n's centre moved up into n1 and down into n2 (n may be n1).
  void perturb(int n, int n1, int n2) {
    const std::vector<float> v = cl_[n].mean;
    if (n != n1) cl_[n1].mean = v;
    if (n != n2) cl_[n2].mean = v;
    std::vector<float>& v1 = cl_[n1].mean;
    std::vector<float>& v2 = cl_[n2].mean;
    for (int i = 0; i < dim_; ++i) {
      float x = float(std::fabs(v[i] * 0.01));
      if (x < 0.0001) x = 0.0001f;
      v1[i] += x;
      v2[i] -= x;
    }
  }

  int biggest() const {
    float max_cost = cl_[0].ave_cost;
    int b = 0;
    for (int n = 1; n < cur_; ++n)
      if (cl_[n].ave_cost > max_cost) {
        max_cost = cl_[n].ave_cost;
        if (cl_[n].size >= s_.opt.min_size) b = n;
      }
    return b;
  }

  int fullest() const {
    int max = cl_[0].size, f = 0;
    for (int n = 1; n < cur_; ++n)
      if (cl_[n].size > max) { max = cl_[n].size; f = n; }
    return f;
  }

  void covariance(int n) {
    Cluster& c = cl_[n];
    if (s_.cov == ClusterCov::None) return;
    std::vector<double> sq(dim_, 0.0);
    for (size_t i = 0; i < items_.size(); ++i) {
      if (map_[i] != n) continue;
      for (int j = 0; j < dim_; ++j) {
        const double x = float(items_[i][j] - c.mean[j]);
        sq[j] += x * x;
      }
    }
    c.var.resize(dim_);
    const double nx = c.size;
    for (int j = 0; j < dim_; ++j)
      c.var[j] = float(s_.cov == ClusterCov::InvDiag ? nx / sq[j] : sq[j] / nx);
    if (s_.cov == ClusterCov::Full) c.inv = inverse_covariance(n);
  }

  std::vector<float> inverse_covariance(int n) const {
    const Cluster& c = cl_[n];
    std::vector<double> xs(size_t(dim_) * (dim_ + 1) / 2, 0.0);
    for (size_t i = 0; i < items_.size(); ++i) {
      if (map_[i] != n) continue;
      for (int j = 0; j < dim_; ++j)
        for (int k = 0; k <= j; ++k) {
          const double x = float(items_[i][j] - c.mean[j]), y = float(items_[i][k] - c.mean[k]);
          xs[j * (j + 1) / 2 + k] += x * y;
        }
    }
    TriMat t;
    t.n = dim_;
    t.v.resize(xs.size());
    for (size_t k = 0; k < xs.size(); ++k) t.v[k] = float(xs[k] / double(c.size));
    cov_invert(t);
    return t.v;
  }

  const std::vector<const float*>& items_;
  int dim_;
  ClusterSetup s_;
  std::vector<Cluster> cl_;
  std::vector<int> map_;
  int cur_ = 1;
  mutable std::vector<float> tmp_;
};

void check_items(size_t n_items, int nc) {
  if (int(n_items) < nc)
    raise(7120, strf("InitClustering: only %d items for %d clusters", int(n_items), nc));
}

}  // namespace

std::vector<Cluster> flat_cluster(const std::vector<const float*>& items, int dim, int nc,
                                  const ClusterSetup& setup) {
  check_items(items.size(), nc);
  return Clusterer(items, dim, nc, setup).flat();
}

std::vector<Cluster> flat_cluster(const std::vector<const float*>& items, int dim, int nc,
                                  const ClusterOptions& opt, bool full) {
  ClusterSetup s;
  s.opt = opt;
  s.cov = full ? ClusterCov::Full : ClusterCov::Diag;
  return flat_cluster(items, dim, nc, s);
}

std::vector<Cluster> tree_cluster(const std::vector<const float*>& items, int dim, int nc,
                                  const ClusterSetup& setup) {
  check_items(items.size(), nc);
  for (int n = nc; n > 2; n /= 2)
    if (n % 2 == 1) raise(7172, strf("NumTreeNodes: nc %d not a power of 2", nc));
  return Clusterer(items, dim, 2 * nc - 1, setup).tree(nc);
}

}  // namespace ghtk
