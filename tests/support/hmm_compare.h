// Comparing HMM sets value by value, model by model (HTK writes models in
// hash order, so never line by line), and a scratch copy of the golden
// recipe's inputs for runs of the training tools.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hmmdefs/mmf/mmf.h"
#include "tests/support/testing.h"

namespace ghtk::test {

inline bool close_rel(double a, double b, double rel, double abs_tol) {
  return std::fabs(a - b) <= std::max(abs_tol, rel * std::max(std::fabs(a), std::fabs(b)));
}

// Loads an MMF with an HMM list.
inline HmmSet load_mmf(const std::string& mmf, const std::string& list) {
  return load_hmm_set(std::vector<std::string>{mmf}, list, MmfConfig{}, nullptr);
}

// Same models (by name), same structure, values within rel (abs_tol near 0).
// Returns the number of mismatching values (each is also an EXPECT failure,
// reported at most 20 times).
inline int compare_sets(const HmmSet& a, const HmmSet& b, double rel, double abs_tol,
                        double* worst = nullptr) {
  int bad = 0;
  double w = 0.0;
  auto check = [&](double x, double y, const std::string& what) {
    const double scale = std::max(std::fabs(x), std::fabs(y));
    if (scale > abs_tol) w = std::max(w, std::fabs(x - y) / scale);
    if (!close_rel(x, y, rel, abs_tol)) {
      if (++bad <= 20) ADD_FAILURE() << what << ": " << x << " vs " << y;
    }
  };
  EXPECT_EQ(a.num_physical(), b.num_physical());
  for (const HmmDef* ha : a.physical_hmms()) {
    const HmmDef* hb = b.find_physical(ha->name);
    if (!hb) {
      ADD_FAILURE() << "model " << ha->name << " missing";
      ++bad;
      continue;
    }
    EXPECT_EQ(ha->num_states, hb->num_states) << ha->name;
    if (ha->num_states != hb->num_states) continue;
    const int N = ha->num_states;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        const double pa = ha->trans->prob(i, j), pb = hb->trans->prob(i, j);
        EXPECT_EQ(pa == 0.0, pb == 0.0) << ha->name << " trans " << i << "," << j;
        check(pa, pb, ha->name + " trans");
      }
    for (int i = 1; i + 1 < N; ++i) {
      const StateInfo& ia = *ha->states[i];
      const StateInfo& ib = *hb->states[i];
      const std::string st = ha->name + " state " + std::to_string(i + 1);
      EXPECT_EQ(ia.streams.size(), ib.streams.size()) << st;
      if (ia.streams.size() != ib.streams.size()) continue;
      EXPECT_EQ(!ia.weights, !ib.weights) << st << " stream weights";
      if (ia.weights && ib.weights)
        for (int s = 0; s < ia.weights->size(); ++s)
          check(ia.weights->v[s], ib.weights->v[s], st + " stream weight");
      for (size_t s = 0; s < ia.streams.size(); ++s) {
        const StreamElem& sa = ia.streams[s];
        const StreamElem& sb = ib.streams[s];
        EXPECT_EQ(sa.num_mix(), sb.num_mix());
        if (sa.num_mix() != sb.num_mix()) continue;
        for (int m = 0; m < sa.num_mix(); ++m) {
          const std::string at = st + " stream " + std::to_string(s + 1) + " mix " +
                                 std::to_string(m + 1);
          check(sa.mix[m].weight, sb.mix[m].weight, at + " weight");
          const MixPdf& pa = *sa.mix[m].pdf;
          const MixPdf& pb = *sb.mix[m].pdf;
          EXPECT_EQ(pa.mean->size(), pb.mean->size());
          if (pa.mean->size() != pb.mean->size()) continue;
          for (int k = 0; k < pa.mean->size(); ++k) {
            check(pa.mean->v[k], pb.mean->v[k], at + " mean");
            if (pa.var && pb.var) check(pa.var->v[k], pb.var->v[k], at + " var");
          }
          check(pa.gconst, pb.gconst, at + " gconst");
        }
      }
    }
  }
  if (worst) *worst = w;
  return bad;
}

// A scratch copy of the golden recipe's inputs: corpus/ symlink, config,
// train.scp, models.lst.
inline void setup_recipe_dir(const TempDir& d) {
  run("ln -s " + golden("corpus") + " corpus && cp " + golden("htk/config") + " " +
          golden("htk/train.scp") + " " + golden("htk/models.lst") + " .",
      d.path());
}

}  // namespace ghtk::test
