#include "hmmdefs/train/linear_cluster.h"

#include <cmath>

#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

class FlatClusterer {
 public:
  FlatClusterer(const std::vector<const float*>& items, int dim, int nc, const ClusterOptions& o,
                bool full)
      : items_(items), dim_(dim), opt_(o), full_(full), cl_(nc), map_(items.size(), 0) {
    for (Cluster& c : cl_) c.mean.assign(dim, 0.0f);
    cl_[0].size = int(items.size());
    cl_[0].ave_cost = 1.0f;
    centres(0, 0);
  }

  std::vector<Cluster> run() {
    const int nc = int(cl_.size());
    for (int c = 1; c < nc; ++c) {
      perturb(biggest(), c);
      cur_ = c + 1;
      float old_cost = 1e10f;
      for (int iter = 0;; ++iter) {
        int repair = 0, empty;
        float cost = 0.0f;
        while ((empty = allocate(cost)) >= 0 && ++repair <= cur_) perturb(fullest(), empty);
        if (empty >= 0)
          raise(7120, strf("FlatCluster: Failed to make %d clusters at iter %d", cur_, iter));
        const bool converged = iter >= opt_.max_iter || (old_cost - cost) / old_cost < 0.001;
        centres(0, cur_ - 1);
        old_cost = cost;
        if (converged) break;
      }
    }
    for (int n = 0; n < nc; ++n) covariance(n);
    return cl_;
  }

 private:
  float distance(const float* v, const std::vector<float>& c) const {
    double sum = 0.0;
    for (int i = 0; i < dim_; ++i) {
      const double x = float(v[i] - c[i]);
      sum += x * x;
    }
    return float(std::sqrt(sum));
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
      if (cl_[n].size < opt_.min_size) return n;
      cl_[n].ave_cost /= float(cl_[n].size);
    }
    return -1;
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

  // Cluster n keeps its centre moved up, cluster n2 gets it moved down.
  void perturb(int n, int n2) {
    std::vector<float>& v = cl_[n].mean;
    if (n != n2) cl_[n2].mean = v;
    std::vector<float>& v2 = cl_[n2].mean;
    for (int i = 0; i < dim_; ++i) {
      float x = float(std::fabs(v[i] * 0.01));
      if (x < 0.0001) x = 0.0001f;
      v[i] += x;
      v2[i] -= x;
    }
  }

  int biggest() const {
    float max_cost = cl_[0].ave_cost;
    int b = 0;
    for (int n = 1; n < cur_; ++n)
      if (cl_[n].ave_cost > max_cost) {
        max_cost = cl_[n].ave_cost;
        if (cl_[n].size >= opt_.min_size) b = n;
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
    std::vector<double> sq(dim_, 0.0);
    for (size_t i = 0; i < items_.size(); ++i) {
      if (map_[i] != n) continue;
      for (int j = 0; j < dim_; ++j) {
        const double x = float(items_[i][j] - c.mean[j]);
        sq[j] += x * x;
      }
    }
    c.var.resize(dim_);
    for (int j = 0; j < dim_; ++j) c.var[j] = float(sq[j] / double(c.size));
    if (!full_) return;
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
    c.inv = t.v;
  }

  const std::vector<const float*>& items_;
  int dim_;
  ClusterOptions opt_;
  bool full_;
  std::vector<Cluster> cl_;
  std::vector<int> map_;
  int cur_ = 1;
};

}  // namespace

std::vector<Cluster> flat_cluster(const std::vector<const float*>& items, int dim, int nc,
                                  const ClusterOptions& opt, bool full) {
  if (int(items.size()) < nc)
    raise(7120, strf("InitClustering: only %d items for %d clusters", int(items.size()), nc));
  return FlatClusterer(items, dim, nc, opt, full).run();
}

}  // namespace ghtk
