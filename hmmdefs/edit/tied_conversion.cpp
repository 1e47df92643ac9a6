#include "hmmdefs/edit/tied_conversion.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"

namespace ghtk {

namespace {

// The distinct Gaussians of each stream in HTK's scan order (models in
// table order, each state and Gaussian once).
std::vector<std::vector<MixPdfPtr>> scan_pools(const HmmSet& hs) {
  std::vector<std::vector<MixPdfPtr>> pools(hs.opts.num_streams());
  std::unordered_set<const void*> seen;
  for (const HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i) {
      const StateInfo* si = h->states[i].get();
      if (!seen.insert(si).second) continue;
      for (size_t s = 0; s < si->streams.size(); ++s)
        for (const MixtureElem& me : si->streams[s].mix)
          if (seen.insert(me.pdf.get()).second) pools[s].push_back(me.pdf);
    }
  return pools;
}

// HTK's cmpMix: macros by name length, then by name; others keep their order.
void sort_pool(std::vector<MixPdfPtr>& pool) {
  std::stable_sort(pool.begin(), pool.end(), [](const MixPdfPtr& a, const MixPdfPtr& b) {
    if (a->macro.empty() || b->macro.empty()) return false;
    if (a->macro.size() != b->macro.size()) return a->macro.size() < b->macro.size();
    return a->macro < b->macro;
  });
}

// The stream's log weight of each pool Gaussian (HTK CalcTMWeights' first half).
std::vector<double> pool_log_weights(const StreamElem& se, const std::vector<MixPdfPtr>& pool) {
  size_t n = pool.size();
  std::vector<double> v(n, LZERO);
  for (size_t m = 0; m < n; ++m) {
    if (se.mix.size() == n) {
      auto it = std::find_if(se.mix.begin(), se.mix.end(), [&](const MixtureElem& me) { return me.pdf == pool[m]; });
      if (it == se.mix.end()) raise(2693, "CalcTMWeights: Cannot find matching mixture");
      v[m] = it->weight > MINMIX ? std::log(static_cast<double>(it->weight)) : LZERO;
      continue;
    }
    for (const MixtureElem& me : se.mix)
      if (me.weight > MINMIX)
        v[m] = log_add(v[m], std::log(static_cast<double>(me.weight)) +
                                 gaussian_log_prob(*me.pdf, pool[m]->mean->v.data()));
  }
  return v;
}

// HTK CalcTMWeights' second half: floors, then normalises what is above.
std::vector<float> floored_weights(std::vector<double> v, double join_floor) {
  size_t n = v.size();
  double max_w = LZERO;
  for (double w : v) max_w = std::max(max_w, w);
  double floor = join_floor * MINMIX;
  double log_floor = floor > 0.0 ? std::log(floor * n) : LZERO;
  double w_sum = 0.0, f_sum = 0.0;
  for (double& w : v) {
    double d = w - max_w;
    if (d < log_floor) {
      w = floor;
      f_sum += floor;
    } else {
      w = std::exp(d);
      w_sum += w;
    }
  }
  if (f_sum >= 0.9) raise(2634, "CalcTMWeights: Join Floor too high");
  if (w_sum == 0.0) raise(2691, "CalcTMWeights: No positive weights");
  w_sum /= (1 - f_sum);
  std::vector<float> out(n);
  for (size_t m = 0; m < n; ++m) out[m] = static_cast<float>(v[m] > floor ? v[m] / w_sum : v[m]);
  return out;
}

}  // namespace

int convert_to_tied(HmmSet& hs, const std::string& name, float join_floor) {
  std::vector<std::vector<MixPdfPtr>> pools = scan_pools(hs);
  for (auto& p : pools) sort_pool(p);
  int rebuilt = 0;
  std::unordered_set<const StreamElem*> done;
  for (HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (size_t s = 0; s < h->states[i]->streams.size(); ++s) {
        StreamElem& se = h->states[i]->streams[s];
        if (!done.insert(&se).second) continue;
        std::vector<float> w = floored_weights(pool_log_weights(se, pools[s]), join_floor);
        se.mix.assign(pools[s].size(), MixtureElem{});
        for (size_t m = 0; m < w.size(); ++m) se.mix[m] = {w[m], pools[s][m]};
        ++rebuilt;
      }
  for (MacroEntry* m : hs.table_order())
    if (m->type == 'm') hs.delete_macro(*m);
  hs.tied_pools.assign(pools.size(), TiedPool{});
  for (size_t s = 0; s < pools.size(); ++s) {
    TiedPool& tp = hs.tied_pools[s];
    tp.name = name + "_" + std::to_string(s + 1) + "_";
    tp.mixes = pools[s];
    for (size_t m = 0; m < pools[s].size(); ++m) {
      MacroEntry body;
      body.mix = pools[s][m];
      hs.define_macro('m', tp.name + std::to_string(m + 1), hs.edit_fidx, body);
    }
  }
  hs.kind = HSetKind::Tied;
  return rebuilt;
}

}  // namespace ghtk
