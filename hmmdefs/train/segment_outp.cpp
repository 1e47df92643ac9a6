#include "hmmdefs/train/segment_outp.h"

#include "hmmdefs/model/likelihood.h"

#include <cmath>
#include <unordered_set>

#include "htkio/base/choleski.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

float diag_logp(const MixPdf& mp, const float* x) {
  const float* mu = mp.mean->v.data();
  const float* var = mp.var->v.data();
  const int n = mp.mean->size();
  float sum = mp.gconst;
  for (int i = 0; i < n; ++i) {
    const float d = x[i] - mu[i];
    sum += d * d / var[i];
  }
  return static_cast<float>(-0.5 * sum);
}

float full_logp(const MixPdf& mp, const float* x) {
  const int n = mp.mean->size();
  static thread_local std::vector<float> xmm;
  xmm.resize(n);
  for (int i = 0; i < n; ++i) xmm[i] = x[i] - mp.mean->v[i];
  const TriMat& m = *mp.inv;
  float sum = 0.0f;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = j + 1; i < n; ++i) sum += xmm[i] * xmm[j] * m.at(i, j);
  sum *= 2;
  sum += mp.gconst;
  for (int i = 0; i < n; ++i) sum += xmm[i] * xmm[i] * m.at(i, i);
  return static_cast<float>(-0.5 * sum);
}

float mix_logp(const MixPdf& mp, const float* x) {
  return mp.ckind == CovKind::Full ? full_logp(mp, x) : diag_logp(mp, x);
}

float cov_invert(TriMat& c) {
  const int n = c.n;
  std::vector<double> L, x(n), y(n);
  if (!choleski(c.v.data(), c.n, L))
    raise(5220, strf("CovInvert: [%f ...] not invertible", double(c.at(0, 0))));
  float ldet = 0.0f;
  for (int col = 0; col < n; ++col) {
    // Solve L y = e_col, then L' x = y.
    for (int j = 0; j < col; ++j) y[j] = 0.0;
    y[col] = 1.0 / L[col * n + col];
    for (int j = col + 1; j < n; ++j) {
      double sum = 0.0;
      for (int k = col; k < j; ++k) sum -= L[j * n + k] * y[k];
      y[j] = sum / L[j * n + j];
    }
    x[n - 1] = y[n - 1] / L[(n - 1) * n + n - 1];
    for (int j = n - 2; j >= 0; --j) {
      double sum = y[j];
      for (int k = j + 1; k < n; ++k) sum -= L[k * n + j] * x[k];
      x[j] = sum / L[j * n + j];
    }
    for (int i = col; i < n; ++i) c.at(i, col) = float(x[i]);
    ldet = float(ldet + std::log(L[col * n + col]));
  }
  return float(2.0 * ldet);
}

float cov_det(const TriMat& c) {
  std::vector<double> L;
  if (!choleski(c.v.data(), c.n, L))
    raise(5220, strf("CovDet: [%f ...] not invertible", double(c.at(0, 0))));
  return choleski_log_det(L, c.n);
}

void fix_full_gconst(MixPdf& mp, float ldet) {
  mp.gconst = float(mp.inv->n * std::log(TPI) + ldet);
}

void fix_mix_gconst(MixPdf& mp) {
  if (mp.ckind == CovKind::Full)
    fix_full_gconst(mp, -cov_det(*mp.inv));
  else
    fix_gconst(mp);
}

void fix_all_mix_gconsts(HmmSet& hs) {
  std::unordered_set<const MixPdf*> done;
  for (HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (StreamElem& se : h->state(i).streams)
        for (MixtureElem& me : se.mix)
          if (me.weight > MINMIX && done.insert(me.pdf.get()).second) fix_mix_gconst(*me.pdf);
}

std::vector<int> stream_offsets(const std::vector<int>& swidth) {
  std::vector<int> off(swidth.size(), 0);
  for (size_t s = 1; s < swidth.size(); ++s) off[s] = off[s - 1] + swidth[s - 1];
  return off;
}

namespace {

float stream_logp(const StreamElem& se, const float* x) {
  if (se.num_mix() == 1) return mix_logp(*se.mix[0].pdf, x);
  double bx = LZERO;
  for (const MixtureElem& me : se.mix) {
    const float wt = me.weight < MINMIX ? float(LZERO) : float(std::log(double(me.weight)));
    if (wt > LMINMIX) bx = log_add(bx, double(wt) + double(mix_logp(*me.pdf, x)));
  }
  return static_cast<float>(bx);
}

}  // namespace

float state_logp(const StateInfo& st, const std::vector<int>& swidth, const float* x) {
  const int S = static_cast<int>(st.streams.size());
  if (S == 1 && !st.weights) return stream_logp(st.streams[0], x);
  float bx = 0.0f;
  int off = 0;
  for (int s = 0; s < S; ++s) {
    const float w = st.weights ? st.weights->v[s] : 1.0f;
    bx += w * stream_logp(st.streams[s], x + off);
    off += swidth[s];
  }
  return bx;
}

void require_diag_or_full(const HmmDef& hmm, int code, const char* where) {
  for (int i = 1; i + 1 < hmm.num_states; ++i)
    for (const StreamElem& se : hmm.state(i).streams)
      for (const MixtureElem& me : se.mix)
        if (me.pdf->ckind != CovKind::Diag && me.pdf->ckind != CovKind::Full)
          raise(code, strf("%s: bad cov kind %s (only DIAGC and FULLC are supported)", where,
                           cov_kind_name(me.pdf->ckind)));
}

}  // namespace ghtk
