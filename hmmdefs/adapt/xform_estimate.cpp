#include "hmmdefs/adapt/xform_estimate.h"

#include <cmath>

#include <Eigen/Dense>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

// HTK's AccStruct: per row of the transform, k (the row's block plus the
// bias) and the lower triangle of G.
struct RowStats {
  double occ = 0.0;
  std::vector<int> blocks;
  std::vector<Vec> k;
  std::vector<Mat> g;
  int dim = 0;
};

RowStats make_row_stats(const std::vector<int>& blocks, bool bias) {
  RowStats r;
  r.blocks = blocks;
  for (int b : blocks)
    for (int i = 0; i < b; ++i) {
      const int d = bias ? b + 1 : b;
      r.k.push_back(Vec::Zero(d));
      r.g.push_back(Mat::Zero(d, d));
      ++r.dim;
    }
  return r;
}


// Calls f(row, start, bs, i) for each row of the transform: its block's
// first dimension and size, and the row within the block.
template <class F>
void for_rows(const RowStats& r, F f) {
  for (size_t b = 0, row = 0, start = 0; b < r.blocks.size(); start += r.blocks[b], ++b)
    for (int i = 0; i < r.blocks[b]; ++i, ++row) f(row, start, r.blocks[b], i);
}

// HTK's AccMLLRPDFStats: products in single precision, sums in double.
void add_mllr_mean(const SpeakerStats::Component& c, bool bias, RowStats& r) {
  const std::vector<float>& mean = c.pdf->mean->v;
  for_rows(r, [&](size_t row, size_t start, int bs, int) {
    const float icov = inv_var(*c.pdf, static_cast<int>(row));
    const float scale = c.occ * icov;
    Vec& k = r.k[row];
    Mat& g = r.g[row];
    for (int j = 0; j < bs; ++j) {
      const float mj = mean[start + j];
      k[j] += static_cast<float>(c.sum[row] * mj * icov);
      for (int l = 0; l <= j; ++l) g(j, l) += static_cast<float>(scale * mj * mean[start + l]);
      if (bias) g(bs, j) += static_cast<float>(scale * mj);
    }
    if (bias) {
      k[bs] += static_cast<float>(c.sum[row] * icov);
      g(bs, bs) += scale;
    }
  });
}

// HTK's AccCMLLRPDFStats.
void add_cmllr(const SpeakerStats::Component& c, bool bias, RowStats& r) {
  const std::vector<float>& mean = c.pdf->mean->v;
  for_rows(r, [&](size_t row, size_t start, int bs, int) {
    const float icov = inv_var(*c.pdf, static_cast<int>(row));
    const float scale = c.occ * icov;
    for (int j = 0; j < bs; ++j) {
      const float sj = c.sum[start + j];
      r.k[row][j] += static_cast<float>(sj * mean[row] * icov);
      if (bias) r.g[row](bs, j) += static_cast<float>(icov * sj);
    }
    if (bias) {
      r.k[row][bs] += static_cast<float>(scale * mean[row]);
      r.g[row](bs, bs) += scale;
    }
  });
}

// HTK's AccCMLLRBaseStats: the class's weighted outer products.
void add_class_outer(const SpeakerStats::ClassOuter& o, RowStats& r) {
  for (size_t row = 0; row < o.tri.size() && row < r.g.size(); ++row) {
    const int bs = o.block_of_dim[row];
    for (int j = 0, p = 0; j < bs; ++j)
      for (int l = 0; l <= j; ++l, ++p) r.g[row](j, l) += o.tri[row][p];
  }
}

// The statistics of base class cls added to r (HTK's AccMixPDFStats over
// the class, then its base statistics).
void add_class(const SpeakerStats& st, int cls, const AdaptSettings& s, RowStats& r) {
  for (int ci : st.class_components(cls)) {
    const SpeakerStats::Component& c = st.components()[ci];
    if (!(c.occ > s.min_occ)) continue;
    r.occ += c.occ;
    if (s.kind == XFormKind::MllrMean)
      add_mllr_mean(c, s.use_bias, r);
    else
      add_cmllr(c, s.use_bias, r);
  }
  if (st.has_outer()) add_class_outer(st.outer(cls), r);
}

// The symmetric matrix of a lower triangle (HTK's Tri2DMat).
Mat full(const Mat& lower) {
  Mat m = lower;
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < i; ++j) m(j, i) = m(i, j);
  return m;
}

// HTK's InvSVD: singular values below 1e-8 of the largest count as zero.
Mat inv_svd(const Mat& a) {
  Eigen::JacobiSVD<Mat> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Vec w = svd.singularValues();
  const double wmin = (w.size() ? w.maxCoeff() : 0.0) * 1.0e-8;
  for (int k = 0; k < w.size(); ++k) w[k] = w[k] < wmin ? 0.0 : 1.0 / w[k];
  return svd.matrixV() * w.asDiagonal() * svd.matrixU().transpose();
}

LinXForm new_lin_xform(const std::vector<int>& blocks, bool bias) {
  LinXForm xf;
  for (int b : blocks) {
    xf.vec_size += b;
    xf.block_size.push_back(b);
    xf.blocks.push_back(XFormBlock{b, b, std::vector<float>(static_cast<size_t>(b) * b, 0.0f)});
  }
  if (bias) xf.bias.assign(xf.vec_size, 0.0f);
  return xf;
}

// HTK's EstMLLRMeanXForm: row i of A (and the bias) = G_i^-1 k_i, summed
// into the single-precision transform term by term as HTK does.
void solve_mllr_mean(const RowStats& r, LinXForm& xf) {
  const bool bias = !xf.bias.empty();
  for (size_t b = 0, row = 0; b < r.blocks.size(); ++b) {
    const int bs = r.blocks[b], dim = bias ? bs + 1 : bs;
    std::vector<float>& A = xf.blocks[b].m;
    for (int i = 0; i < bs; ++i, ++row) {
      const Mat inv = inv_svd(full(r.g[row]));
      const Vec& k = r.k[row];
      for (int j = 0; j < bs; ++j)
        for (int l = 0; l < dim; ++l) A[i * bs + j] += inv(j, l) * k[l];
      if (!bias) continue;
      float& bv = xf.bias[row];
      bv = 0.0f;
      for (int l = 0; l < dim; ++l) bv += inv(dim - 1, l) * k[l];
    }
  }
}

// ---- CMLLR (HTK's EstCMLLRXForm and helpers) ----

double alpha_like(double a, double b, double c, double alpha) {
  return -c * std::log(std::fabs(alpha * a + b)) - (alpha * alpha * a) / 2;
}

// HTK's GetAlpha: the root of the row's quadratic with the larger likelihood.
double get_alpha(const Mat& invg, const Vec& k, double occ, const Vec& cof, XFormEstimateLog& log) {
  const int bs = static_cast<int>(cof.size()), dim = static_cast<int>(k.size());
  Vec tvec = Vec::Zero(dim);
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < bs; ++j) tvec[i] += cof[j] * invg(i, j);
  double a = 0, b = 0;
  const double c = -occ;
  for (int i = 0; i < bs; ++i) {
    a += tvec[i] * cof[i];
    b += tvec[i] * k[i];
  }
  if (bs != dim) b += tvec[dim - 1] * k[dim - 1];
  double tmp = b * b - 4 * a * c;
  if (tmp < 0) {
    log.lines.push_back(strf("WARNING: accumulates incorrect (%f < 0) - resetting", tmp));
    tmp = 0;
  }
  tmp = std::sqrt(tmp);
  const double alpha1 = (-b + tmp) / (2 * a), alpha2 = (-b - tmp) / (2 * a);
  return alpha_like(a, b, c, alpha2) > alpha_like(a, b, c, alpha1) ? alpha2 : alpha1;
}

// HTK's GetRowLike for row weights w (g: lower triangle).
double row_like(const Mat& g, const Vec& k, const Vec& cof, double occ, const Vec& w) {
  const int n = static_cast<int>(w.size());
  const Mat t = full(g.topLeftCorner(n, n));
  double like = 0, det = 0;
  for (int i = 0; i < n; ++i) {
    double tv = 0;
    for (int j = 0; j < n; ++j) tv += w[j] * t(i, j);
    like += (tv - 2 * k[i]) * w[i];
  }
  for (int i = 0; i < cof.size(); ++i) det += cof[i] * w[i];
  return std::log(std::fabs(det)) * occ - like / 2;
}

// HTK's DMatCofact: the cofactors of row r of a, and its determinant.
double cofactors(const Mat& a, int r, Vec& cof) {
  Eigen::PartialPivLU<Mat> lu(a);
  const double det = lu.determinant();
  if (det == 0.0) return 0.0;
  Vec e = Vec::Zero(a.rows());
  e[r] = 1.0;
  cof = lu.solve(e) * det;
  return det;
}

// HTK's InitCMLLRXForm: a diagonal start, row by row from the 2x2 (or 1x1)
// statistics, kept only if better than the identity.
void init_cmllr(const RowStats& r, bool bias, Vec& diag, Vec& bvec, XFormEstimateLog& log) {
  const int ld = bias ? 2 : 1;
  Vec cof = Vec::Ones(1);
  for (size_t b = 0, row = 0; b < r.blocks.size(); ++b) {
    const int bs = r.blocks[b], dim = bias ? bs + 1 : bs;
    for (int i = 0; i < bs; ++i, ++row) {
      Mat lg(ld, ld);
      Vec lk(ld);
      lg(0, 0) = r.g[row](i, i);
      lk[0] = r.k[row][i];
      if (bias) {
        lg(0, 1) = lg(1, 0) = r.g[row](dim - 1, i);
        lg(1, 1) = r.g[row](dim - 1, dim - 1);
        lk[1] = r.k[row][dim - 1];
      }
      const Mat invg = inv_svd(lg);
      const double alpha = get_alpha(invg, lk, r.occ, cof, log);
      Vec tvec(ld);
      tvec[0] = alpha * cof[0] + lk[0];
      if (bias) tvec[1] = lk[1];
      Vec tw = Vec::Zero(ld);
      for (int l = 0; l < ld; ++l) tw[0] += invg(0, l) * tvec[l];
      if (bias) {
        tw[ld - 1] = 0;
        for (int l = 0; l < ld; ++l) tw[ld - 1] += invg(ld - 1, l) * tvec[l];
      }
      Vec iw = Vec::Zero(ld);
      iw[0] = 1;
      const double like_new = row_like(lg, lk, cof, r.occ, tw);
      const double like_old = row_like(lg, lk, cof, r.occ, iw);
      const Vec& pick = like_new < like_old ? iw : tw;
      if (like_new < like_old && like_old / like_new > 1.00001)
        log.lines.push_back(strf(" Issue in intialising row %d of block %d (%f->%f)", i + 1,
                                 static_cast<int>(b + 1), like_new / r.occ, like_old / r.occ));
      diag[row] = pick[0];
      if (bias) bvec[row] = pick[1];
    }
  }
}

// One row update of block A (HTK's inner loop of EstCMLLRXForm); returns
// the determinant of A with this row.
double update_cmllr_row(const RowStats& r, const Mat& invg, size_t row, int i, int b, int iter,
                        bool bias, Mat& A, double& bias_v, XFormEstimateLog& log) {
  const int bs = static_cast<int>(A.rows()), dim = bias ? bs + 1 : bs;
  Vec iniw = Vec::Zero(dim);
  for (int j = 0; j < bs; ++j) iniw[j] = A(i, j);
  if (bias) iniw[dim - 1] = bias_v;
  Vec cof = Vec::Zero(bs);
  double det = cofactors(A, i, cof);
  const Vec& k = r.k[row];
  const double alpha = get_alpha(invg, k, r.occ, cof, log);
  Vec tvec(dim), w = Vec::Zero(dim);
  for (int j = 0; j < bs; ++j) tvec[j] = alpha * cof[j] + k[j];
  if (bias) tvec[dim - 1] = k[dim - 1];
  for (int j = 0; j < dim; ++j)
    for (int l = 0; l < dim; ++l) w[j] += invg(j, l) * tvec[l];
  const double like_new = row_like(r.g[row], k, cof, r.occ, w);
  const double like_old = row_like(r.g[row], k, cof, r.occ, iniw);
  if (like_new > like_old) {
    det = 0;
    for (int j = 0; j < bs; ++j) {
      A(i, j) = w[j];
      det += cof[j] * w[j];
    }
    if (bias) bias_v = w[dim - 1];
  } else if (like_old / like_new > 1.00001) {
    log.lines.push_back(strf("  Not updating transform (Block: %d Row: %d Iter: %d (%f %f))", b + 1,
                             i + 1, iter, like_new / r.occ, like_old / r.occ));
  }
  return det;
}

void solve_cmllr(const RowStats& r, int max_iter, LinXForm& xf, XFormEstimateLog& log) {
  const bool bias = !xf.bias.empty();
  Vec diag = Vec::Zero(xf.vec_size), bvec = Vec::Zero(xf.vec_size);
  init_cmllr(r, bias, diag, bvec, log);
  double tdet = 0, det = 0;
  for (size_t b = 0, cnt = 0; b < r.blocks.size(); cnt += r.blocks[b], ++b) {
    const int bs = r.blocks[b];
    Mat A = Mat::Zero(bs, bs);
    std::vector<Mat> invg(bs);
    for (int i = 0; i < bs; ++i) {
      A(i, i) = diag[cnt + i];
      invg[i] = inv_svd(full(r.g[cnt + i]));
    }
    for (int iter = 1; iter <= max_iter; ++iter)
      for (int i = 0; i < bs; ++i)
        det = update_cmllr_row(r, invg[i], cnt + i, i, static_cast<int>(b), iter, bias, A,
                               bvec[cnt + i], log);
    tdet += std::log(std::fabs(det));
    for (int i = 0; i < bs; ++i)
      for (int j = 0; j < bs; ++j) xf.blocks[b].m[i * bs + j] = static_cast<float>(A(i, j));
  }
  for (int i = 0; bias && i < xf.vec_size; ++i) xf.bias[i] = static_cast<float>(bvec[i]);
  xf.log_det = static_cast<float>(tdet * 2);
}

// HTK's EstXForm: one more transform of the set from r.
void add_xform(const RowStats& r, const AdaptSettings& s, AdaptXForm& x, XFormEstimateLog& log) {
  LinXForm xf = new_lin_xform(r.blocks, s.use_bias);
  if (s.kind == XFormKind::MllrMean)
    solve_mllr_mean(r, xf);
  else
    solve_cmllr(r, s.max_iter, xf, log);
  x.xforms.push_back(std::move(xf));
  if (s.trace & kTraceXForm)
    log.lines.push_back(
        strf("Estimated XForm %d using %f observations", static_cast<int>(x.xforms.size()), r.occ));
}

// ---- regression trees (HTK's ParseTree) ----

struct TreeWalk {
  const RegTree& t;
  const SpeakerStats& st;
  const AdaptSettings& s;
  const std::vector<std::vector<int>>& blocks;
  AdaptXForm& x;
  XFormEstimateLog& log;
  std::vector<float> occ;  // per node, single precision as HTK's nodeOcc

  float node_occ(int n) {
    float o = 0.0f;
    const RegTreeNode& node = t.nodes[n];
    for (int c : node.children) o += node_occ(c);
    for (int b : node.base_classes)
      for (int ci : st.class_components(b - 1)) o += st.components()[ci].occ;
    return occ[n] = o;
  }
  void add_subtree(int n, RowStats& r) {
    for (int c : t.nodes[n].children) add_subtree(c, r);
    for (int b : t.nodes[n].base_classes) add_class(st, b - 1, s, r);
  }
  void generate(int n, const std::vector<char>& classes) {
    if (s.trace & kTraceTree) {
      std::string l = strf("Using node %d (%f) to adapt baseclasses: \n", t.nodes[n].index, occ[n]);
      for (size_t b = 0; b < classes.size(); ++b)
        if (classes[b]) l += strf(" %d", static_cast<int>(b + 1));
      log.lines.push_back(l);
    }
    int first = 0;
    while (first < static_cast<int>(classes.size()) && !classes[first]) ++first;
    RowStats r =
        make_row_stats(blocks[first < static_cast<int>(classes.size()) ? first : 0], s.use_bias);
    add_subtree(n, r);
    add_xform(r, s, x, log);
    for (size_t b = 0; b < classes.size(); ++b)
      if (classes[b]) x.assign[b] = static_cast<int>(x.xforms.size());
  }
  // True when the node (not having enough data) leaves its classes to an
  // ancestor.
  bool parse(int n, std::vector<char>& classes) {
    const RegTreeNode& node = t.nodes[n];
    if (s.trace & kTraceTree) log.lines.push_back(strf("Node %d (%f)", node.index, occ[n]));
    if (occ[n] > s.split_thresh) {
      std::vector<char> local(classes.size(), 0);
      bool gen = false;
      for (int c : node.children) gen = parse(c, local) || gen;
      for (int b : node.base_classes) local[b - 1] = 1;
      if (node.children.empty() || gen) generate(n, local);
      return false;
    }
    for (int c : node.children) parse(c, classes);
    for (int b : node.base_classes) classes[b - 1] = 1;
    return true;
  }
};

}  // namespace

std::vector<std::vector<int>> class_blocks(const BaseClass& bc, const AdaptSettings& s) {
  std::vector<std::vector<int>> out;
  for (const auto& cls : bc.classes)
    out.push_back(!s.block_size.empty() ? s.block_size
                  : cls.empty()         ? std::vector<int>{}
                                        : std::vector<int>{cls[0].pdf->size()});
  return out;
}

AdaptXForm estimate_xform(const BaseClassPtr& bc, const RegTree* t, const SpeakerStats& st,
                          const AdaptSettings& s, XFormEstimateLog& log) {
  if (s.kind != XFormKind::MllrMean && s.kind != XFormKind::Cmllr)
    raise(999, strf("Transform kind %s not currently supported", xform_kind_name(s.kind)));
  AdaptXForm x;
  x.akind = s.adapt_kind;
  x.bclass = bc;
  x.xkind = s.kind;
  x.assign.assign(bc->num_classes(), 0);
  const std::vector<std::vector<int>> blocks = class_blocks(*bc, s);
  if (s.adapt_kind == AdaptKind::Tree) {
    TreeWalk w{*t, st, s, blocks, x, log, std::vector<float>(t->nodes.size(), 0.0f)};
    if (w.node_occ(0) < s.split_thresh) return x;
    std::vector<char> classes(bc->num_classes(), 0);
    w.parse(0, classes);
    return x;
  }
  for (int b = 0; b < bc->num_classes(); ++b) {
    RowStats r = make_row_stats(blocks[b], s.use_bias);
    add_class(st, b, s, r);
    if (r.occ > s.split_thresh) {
      add_xform(r, s, x, log);
      x.assign[b] = static_cast<int>(x.xforms.size());
    }
  }
  return x;
}

}  // namespace ghtk
