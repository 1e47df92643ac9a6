#include "hmmdefs/hinit_outp.h"

#include "hmmdefs/likelihood.h"

#include <cmath>
#include <unordered_set>

#include "htkio/error.h"
#include "htkio/strings.h"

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

void fix_diag_gconst(MixPdf& mp) {
  const std::vector<float>& v = mp.var->v;
  float sum = static_cast<float>(double(v.size()) * std::log(TPI));
  for (float x : v) sum += x <= MINLARG ? float(LZERO) : float(std::log(double(x)));
  mp.gconst = sum;
}

void fix_all_diag_gconsts(HmmSet& hs) {
  std::unordered_set<const MixPdf*> done;
  for (HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (StreamElem& se : h->state(i).streams)
        for (MixtureElem& me : se.mix)
          if (me.weight > MINMIX && done.insert(me.pdf.get()).second) fix_diag_gconst(*me.pdf);
}

std::vector<int> stream_offsets(const std::vector<int>& swidth) {
  std::vector<int> off(swidth.size(), 0);
  for (size_t s = 1; s < swidth.size(); ++s) off[s] = off[s - 1] + swidth[s - 1];
  return off;
}

namespace {

float stream_logp(const StreamElem& se, const float* x) {
  if (se.num_mix() == 1) return diag_logp(*se.mix[0].pdf, x);
  double bx = LZERO;
  for (const MixtureElem& me : se.mix) {
    const float wt = me.weight < MINMIX ? float(LZERO) : float(std::log(double(me.weight)));
    if (wt > LMINMIX) bx = log_add(bx, double(wt) + double(diag_logp(*me.pdf, x)));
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

void require_diagonal(const HmmDef& hmm, int code, const char* where) {
  for (int i = 1; i + 1 < hmm.num_states; ++i)
    for (const StreamElem& se : hmm.state(i).streams)
      for (const MixtureElem& me : se.mix)
        if (me.pdf->ckind != CovKind::Diag)
          raise(code, strf("%s: bad cov kind %s (only DIAGC models are supported)", where,
                           cov_kind_name(me.pdf->ckind)));
}

}  // namespace ghtk
