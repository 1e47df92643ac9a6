#include "hmmdefs/edit/state_clustering.h"

#include <cmath>
#include <vector>

#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/edit/tying.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

constexpr int T_CLUSTERS = 0x0100;

// HTK's Divergence of two single Gaussians, in its single precision.
float divergence(const MixPdf& a, const MixPdf& b) {
  const int n = a.mean->size();
  float sum = 0.0f;
  for (int k = 0; k < n; ++k) {
    const float x = a.mean->v[k] - b.mean->v[k];
    const float v1 = a.var->v[k], v2 = b.var->v[k];
    sum += static_cast<float>(x * x / std::sqrt(static_cast<double>(v1 * v2)));
  }
  return static_cast<float>(std::sqrt(static_cast<double>(sum / static_cast<float>(n))));
}

// StateDistance: the streams' divergences averaged.
float state_distance(const StateInfo& a, const StateInfo& b) {
  float x = 0.0f;
  for (size_t s = 0; s < a.streams.size(); ++s)
    x += divergence(*a.streams[s].mix[0].pdf, *b.streams[s].mix[0].pdf);
  return x / static_cast<float>(a.streams.size());
}

struct Groups {
  std::vector<std::vector<int>> members;  // groups 0..N-1, items in list order
  std::vector<std::vector<float>> idist, gdist;

  int size() const { return static_cast<int>(members.size()); }
  // SetGDist: complete linkage.
  void set_gdist() {
    const int n = size();
    for (int i = 0; i < n; ++i) gdist[i][i] = 0.0f;
    for (int i = 0; i + 1 < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        float maxd = 0.0f;
        for (int q : members[j])
          for (int p : members[i])
            if (idist[p][q] > maxd) maxd = idist[p][q];
        gdist[i][j] = gdist[j][i] = maxd;
      }
  }
  float min_gdist(int* ix, int* jx) const {
    float min = gdist[0][1];
    *ix = 0, *jx = 1;
    for (int i = 0; i + 1 < size(); ++i)
      for (int j = i + 1; j < size(); ++j)
        if (gdist[i][j] < min) min = gdist[i][j], *ix = i, *jx = j;
    return min;
  }
  void merge(int i, int j) {
    members[i].insert(members[i].end(), members[j].begin(), members[j].end());
    members.erase(members.begin() + j);
  }
};

}  // namespace

int cluster_states(HmmSet& hs, const ItemList& l, const StateClusterRequest& req, Reporter& rep) {
  if (l.type != 's') raise(2640, strf("SetIDist: Cant compute distances for %c types", l.type));
  for (const HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (const StreamElem& se : h->states[i]->streams)
        if (se.num_mix() != 1 || se.mix[0].pdf->ckind != CovKind::Diag)
          raise(7399, "Clustering: TC and NC need single-Gaussian diagonal states");
  const int num_items = static_cast<int>(l.items.size());
  if (rep.tracing(T_IND)) rep.printf(" Start %d items\n", num_items);
  Groups g;
  g.idist.assign(num_items, std::vector<float>(num_items, 0.0f));
  for (int i = 0; i < num_items; ++i) g.members.push_back({i});
  for (int i = 0; i + 1 < num_items; ++i)
    for (int j = i + 1; j < num_items; ++j)
      g.idist[i][j] = g.idist[j][i] = state_distance(l.items[i].state_info(), l.items[j].state_info());
  g.gdist = g.idist;
  int i = 0, j = 0;
  float ming = num_items > 1 ? g.min_gdist(&i, &j) : 0.0f;
  while (g.size() > req.num_clusters && ming < req.threshold) {
    g.merge(i, j);
    g.set_gdist();
    ming = g.min_gdist(&i, &j);
  }
  std::vector<float> occ;
  if (req.occupations) {
    if (rep.tracing(T_IND)) rep.printf(" Via %d items before removing outliers\n", g.size());
    for (const std::vector<int>& m : g.members) {
      float sum = 0.0f;
      for (int it : m) {
        auto o = req.occupations->find(&l.items[it].state_info());
        sum += o == req.occupations->end() ? 0.0f : o->second;
      }
      occ.push_back(sum);
    }
    auto sparsest = [&] {
      int s = 0;
      for (int k = 1; k < g.size(); ++k)
        if (occ[k] < occ[s]) s = k;
      return s;
    };
    for (int s = sparsest(); g.size() > 1 && occ[s] < req.outlier_threshold; s = sparsest()) {
      int mini = s == 0 ? 1 : 0;
      for (int k = 1; k < g.size(); ++k)
        if (k != s && g.gdist[s][k] < g.gdist[s][mini]) mini = k;
      g.merge(s, mini);
      occ[s] += occ[mini];
      occ.erase(occ.begin() + mini);
      g.set_gdist();
    }
  }
  if (rep.tracing(T_IND)) rep.printf(" End %d items\n", g.size());
  for (int c = 0; c < g.size(); ++c) {
    if (rep.tracing(T_CLUSTERS)) {
      float min = 99.999f;
      int k = 0;
      for (int o = 0; o < g.size(); ++o)
        if (o != c && g.gdist[c][o] < min) min = g.gdist[c][o], k = o + 1;
      rep.printf("  C.%-2d MinG %6.3f[%d]", c + 1, min, k);
      if (!occ.empty()) rep.printf(" (%.1f) ==", occ[c]);
      for (int it : g.members[c]) rep.printf(" %s", l.items[it].hmm->name.c_str());
      rep.print("\n");
    }
    ItemList tie;
    tie.type = 's';
    for (int it : g.members[c]) tie.items.insert(tie.items.begin(), l.items[it]);
    tie_items(hs, tie, req.macro + std::to_string(c + 1), rep);
  }
  return g.size();
}

}  // namespace ghtk
