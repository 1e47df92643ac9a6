#include "hmmdefs/train/segment_training.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

unsigned parse_init_update_flags(const std::string& s, int code) {
  unsigned f = 0;
  for (char c : s) {
    switch (c) {
      case 'm': f |= UpMeans; break;
      case 'v': f |= UpVars; break;
      case 'w': f |= UpMixes; break;
      case 't': f |= UpTrans; break;
      default: raise(code, strf("SetuFlags: Unknown update flag %c", c));
    }
  }
  return f;
}

std::vector<std::vector<float>> variance_floors(const HmmSet& hs, float min_var) {
  std::vector<std::vector<float>> floors;
  for (int s = 1; s <= hs.opts.num_streams(); ++s) {
    const int width = hs.opts.swidth[s - 1];
    if (const ParamVec* v = hs.var_floor(s)) {
      if (v->size() != width)
        raise(7023, strf("SetVFloor: Macro varFloor%d has vector size %d, should be %d", s,
                         v->size(), width));
      floors.push_back(v->v);
    } else {
      floors.emplace_back(width, min_var);
    }
  }
  return floors;
}

std::unordered_map<const void*, int> variance_uses(const HmmSet& hs) {
  std::unordered_map<const void*, int> uses;
  std::unordered_set<const MixPdf*> seen;
  for (const HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (const StreamElem& se : h->state(i).streams)
        for (const MixtureElem& me : se.mix)
          if (cov_key(*me.pdf) && seen.insert(me.pdf.get()).second) ++uses[cov_key(*me.pdf)];
  return uses;
}

ModelAccs::ModelAccs(HmmDef& hmm, const std::vector<int>& swidth) {
  const int N = hmm.num_states;
  for (int j = 1; j + 1 < N; ++j)
    for (size_t s = 0; s < swidth.size(); ++s) {
      StreamElem& se = hmm.state(j).streams[s];
      wt_[&se].sum.assign(se.num_mix(), 0.0f);
      for (MixtureElem& me : se.mix) {
        mu_[me.pdf->mean.get()].sum.assign(swidth[s], 0.0f);
        const int w = swidth[s];
        va_[cov_key(*me.pdf)].sum.assign(me.pdf->ckind == CovKind::Full ? w * (w + 1) / 2 : w, 0.0f);
      }
    }
  tran.assign(size_t(N) * N, 0.0f);
  occ.assign(N, 0.0f);
}

void ModelAccs::zero() {
  auto clear = [](auto& accs) {
    for (auto& kv : accs) {
      std::fill(kv.second.sum.begin(), kv.second.sum.end(), 0.0f);
      kv.second.occ = 0.0f;
    }
  };
  clear(wt_);
  clear(mu_);
  clear(va_);
  std::fill(tran.begin(), tran.end(), 0.0f);
  std::fill(occ.begin(), occ.end(), 0.0f);
}

void set_transitions(TransMat& tr, const ModelAccs& acc, int zero_code, const char* zero_fmt,
                     int sum_code) {
  const int N = tr.n;
  for (int i = 0; i + 1 < N; ++i) {
    float* row = &tr.logp[size_t(i) * N];
    row[0] = float(LZERO);
    const float occ = acc.occ[i];
    if (occ == 0.0f) raise(zero_code, strf(zero_fmt, i + 1));
    float sum = 0.0f;
    for (int k = 1; k < N; ++k) {
      row[k] = acc.tran[size_t(i) * N + k] / occ;
      sum += row[k];
    }
    if (sum_code && std::fabs(sum - 1.0) > 0.001)
      raise(sum_code, strf("UpTrans: row %d, sum=%f", i + 1, sum));
    for (int k = 1; k < N; ++k) {
      const float x = row[k] / sum;
      row[k] = x < MINLARG ? float(LZERO) : float(std::log(double(x)));
    }
  }
}

}  // namespace ghtk
