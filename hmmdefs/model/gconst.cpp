// gConst = n log(2 pi) + log|Sigma|, summed in single precision in HTK's
// order so that the value written matches HTK's to the last digit.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <unordered_set>
#include <vector>

#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

// log det of a symmetric positive definite matrix by Choleski, as HTK's
// CovDet (double factor, float sum). HtkError 5220 if not positive definite.
float log_det(const TriMat& a) {
  int n = a.n;
  std::vector<double> l(static_cast<size_t>(n) * n, 0.0);
  float ldet = 0.0f;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = a.at(i, j);
      for (int k = 0; k < j; ++k) sum -= l[i * n + k] * l[j * n + k];
      if (i == j) {
        if (sum <= 0.0) raise(5220, strf("CovDet: [%f ...] not invertible", a.at(0, 0)));
        sum = std::sqrt(sum);
      } else {
        sum /= l[j * n + j];
      }
      l[i * n + j] = sum;
    }
  for (int j = 0; j < n; ++j) ldet = static_cast<float>(ldet + std::log(l[j * n + j]));
  return static_cast<float>(2.0 * ldet);
}

}  // namespace

void fix_gconst(MixPdf& mp) {
  switch (mp.ckind) {
    case CovKind::Diag: {
      const std::vector<float>& v = mp.var->v;
      float sum = static_cast<float>(v.size() * std::log(TPI));
      for (float x : v) sum += x <= MINLARG ? static_cast<float>(LZERO) : static_cast<float>(std::log(static_cast<double>(x)));
      mp.gconst = sum;
      break;
    }
    case CovKind::InvDiag: {
      const std::vector<float>& v = mp.var->v;
      float sum = static_cast<float>(v.size() * std::log(TPI));
      for (float x : v) sum += x <= 0.0f ? static_cast<float>(-LZERO) : static_cast<float>(-std::log(static_cast<double>(x)));
      mp.gconst = sum;
      break;
    }
    case CovKind::Full:
      // The matrix is the inverse covariance: log|Sigma| = -log|Sigma^-1|.
      mp.gconst = static_cast<float>(mp.inv->n * std::log(TPI) + -log_det(*mp.inv));
      break;
    case CovKind::LLT:
      mp.gconst = 0.0f;
      break;
    default:
      break;
  }
}

void fix_all_gconsts(HmmSet& hs) {
  std::unordered_set<const MixPdf*> done;
  for (HmmDef* hmm : hs.physical_hmms())
    for (auto& s : hmm->states)
      if (s)
        for (auto& st : s->streams)
          for (auto& me : st.mix)
            if (me.weight > MINMIX && me.pdf && done.insert(me.pdf.get()).second) fix_gconst(*me.pdf);
}

}  // namespace ghtk

namespace ghtk {

int apply_var_floor(HmmSet& hs) {
  int nstreams = hs.opts.num_streams();
  std::vector<const ParamVec*> floors(nstreams);
  for (int s = 1; s <= nstreams; ++s) {
    const ParamVec* f = hs.var_floor(s);
    std::string name = strf("varFloor%d", s);
    if (!f) raise(7023, "ApplyVFLoor: variance floor macro " + name + " not found");
    if (f->size() != hs.opts.swidth[s - 1])
      raise(7023, strf("SetVFloor: Macro %s has vector size %d, should be %d", name.c_str(), f->size(),
                       hs.opts.swidth[s - 1]));
    floors[s - 1] = f;
  }
  int floored = 0;
  std::unordered_set<const MixPdf*> done;
  for (HmmDef* hmm : hs.physical_hmms())
    for (auto& st : hmm->states) {
      if (!st) continue;
      for (int s = 0; s < nstreams; ++s)
        for (auto& me : st->streams[s].mix) {
          MixPdf& mp = *me.pdf;
          if (!done.insert(&mp).second) continue;
          const std::vector<float>& fl = floors[s]->v;
          switch (mp.ckind) {
            case CovKind::Diag:
              for (size_t k = 0; k < fl.size(); ++k)
                if (mp.var->v[k] < fl[k]) mp.var->v[k] = fl[k], ++floored;
              break;
            case CovKind::InvDiag:
              for (size_t k = 0; k < fl.size(); ++k)
                if (mp.var->v[k] > 1.0f / fl[k]) mp.var->v[k] = 1.0f / fl[k], ++floored;
              break;
            case CovKind::Full: {
              // Floor the diagonal of the covariance, stored as its inverse.
              int n = mp.inv->n;
              Eigen::MatrixXd a(n, n);
              for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) a(i, j) = mp.inv->at(i, j);
              Eigen::LLT<Eigen::MatrixXd> llt(a);
              if (llt.info() != Eigen::Success) raise(5220, "CovInvert: matrix not invertible");
              Eigen::MatrixXd cov = llt.solve(Eigen::MatrixXd::Identity(n, n));
              for (int k = 0; k < n; ++k)
                if (cov(k, k) < fl[k]) cov(k, k) = fl[k], ++floored;
              Eigen::MatrixXd inv = cov.llt().solve(Eigen::MatrixXd::Identity(n, n));
              for (int i = 0; i < n; ++i)
                for (int j = 0; j <= i; ++j) mp.inv->at(i, j) = static_cast<float>(inv(i, j));
              break;
            }
            default:
              raise(7023, "ApplyVFLoor: CovKind not (yet) supported");
          }
          fix_gconst(mp);
        }
    }
  return floored;
}

}  // namespace ghtk
