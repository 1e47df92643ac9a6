#include "hmmdefs/edit/mixture_join.h"

#include <cmath>
#include <unordered_set>
#include <vector>

#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/edit/mixture_split.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/log_math.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

// HTK's join set: components kept in order of weight, heaviest first
// (1-based slots; a slot past the count has weight 0).
class JoinSet {
 public:
  explicit JoinSet(int size) : size_(size), slot_(size + 2) {}
  int count() const { return n_; }
  const MixtureElem& operator[](int i) const { return slot_[i]; }

  // HTK's AddJMix: a new component goes before those of equal weight.
  void add(const MixtureElem& me) {
    if (!(n_ < size_ || me.weight > slot_[n_].weight)) return;
    if (n_ == size_) --n_;
    int i = 1;
    while (me.weight < slot_[i].weight) ++i;
    for (int j = n_; j >= i; --j) slot_[j + 1] = slot_[j];
    slot_[i] = me;
    ++n_;
  }
  // HTK's RemTop.
  MixtureElem take_top() {
    if (n_ == 0) raise(2691, "RemTop: Attempt to rem top of empty join set");
    MixtureElem me = slot_[1];
    for (int j = 1; j < n_; ++j) slot_[j] = slot_[j + 1];
    slot_[n_].weight = 0.0f;
    --n_;
    return me;
  }

 private:
  int size_, n_ = 0;
  std::vector<MixtureElem> slot_;
};

// HTK's FixWeights: pool component m's weight is the old mixture's
// likelihood of its mean, relative to the best, floored, normalised.
void fix_weights(std::vector<MixtureElem>& me, const std::string& owner, const StreamElem& old,
                 const JoinSettings& js, Reporter& rep) {
  if (rep.tracing(T_DET)) rep.printf("   For  %-12s  ", owner.c_str());
  double max_w = LZERO;
  for (MixtureElem& e : me) {
    double w = LZERO;
    for (const MixtureElem& sme : old.mix)
      w = log_add(w, std::log(static_cast<double>(sme.weight)) + gaussian_log_prob(*sme.pdf, e.pdf->mean->v.data()));
    e.weight = static_cast<float>(w);
    if (w > max_w) max_w = w;
  }
  double wsum = 0.0, fsum = 0.0;
  const double floor = js.floor * MINMIX, lfloor = std::log(floor * js.size);
  for (MixtureElem& e : me) {
    const double w = e.weight - max_w;
    if (w < lfloor) {
      e.weight = static_cast<float>(floor);
      fsum += floor;
    } else {
      const double ew = std::exp(w);
      e.weight = static_cast<float>(ew);
      wsum += ew;
    }
  }
  if (fsum >= 0.9) raise(2634, "FixWeights: Join Floor too high");
  if (wsum == 0.0) raise(2691, "FixWeights: No positive weights");
  wsum /= (1 - fsum);
  int shown = 0;
  for (size_t m = 0; m < me.size(); ++m) {
    double w = me[m].weight;
    if (!(w > floor)) continue;
    w /= wsum;
    me[m].weight = static_cast<float>(w);
    if (rep.tracing(T_DET)) {
      if ((++shown % 4) == 0) rep.print("\n    ");
      rep.printf(" %3d == %7.4e", static_cast<int>(m) + 1, w);
    }
  }
  if (rep.tracing(T_DET)) rep.print("\n");
}

// The pool: the heaviest distinct components of the streams.
JoinSet gather(const ItemList& l, const JoinSettings& js, Reporter& rep) {
  JoinSet set(js.size);
  std::unordered_set<const MixPdf*> seen;
  int vsize = 0;
  for (const Item& it : l.items) {
    const StreamElem& ste = it.stream_elem();
    const int vs = ste.mix[0].pdf->size();
    if (vsize == 0) vsize = vs;
    else if (vs != vsize) raise(2630, strf("TiePDF: incompatible vector sizes %d vs %d", vs, vsize));
    for (const MixtureElem& me : ste.mix)
      if (seen.insert(me.pdf.get()).second) set.add(me);
  }
  if (rep.tracing(T_BID)) {
    rep.printf("  Joined %d mixtures.", set.count());
    if (set.count() == js.size) rep.print("  [Full set]\n");
    else rep.printf("  [%d more needed]\n", js.size - set.count());
  }
  while (set.count() < js.size) {
    const MixtureElem top = set.take_top();
    MixtureElem m1, m2;
    split_gaussian(top, m1, m2);
    set.add(m1);
    set.add(m2);
  }
  return set;
}

}  // namespace

void tie_pdfs(HmmSet& hs, const ItemList& l, const std::string& name, const JoinSettings& js,
              Reporter& rep) {
  if (js.size == 0) raise(2634, "TiePDF: Join size and floor not set - use JO command");
  JoinSet set = gather(l, js, rep);
  std::vector<MixtureElem> pool;
  for (int m = 1; m <= js.size; ++m) {
    MixPdfPtr p = set[m].pdf;
    const std::string mac = name + std::to_string(m);
    if (!p->macro.empty())
      if (MacroEntry* old = hs.find_macro('m', p->macro)) hs.delete_macro(*old);
    hs.add_macro('m', mac, hs.edit_fidx).mix = p;
    p->macro = mac;
    if (rep.tracing(T_DET | T_MAC)) rep.printf("   Join Macro: ~m:%s created\n", mac.c_str());
    pool.push_back({0.0f, p});
  }
  std::unordered_set<const StreamElem*> done;
  for (const Item& it : l.items) {
    StreamElem& ste = it.stream_elem();
    if (!done.insert(&ste).second) continue;
    std::vector<MixtureElem> me = pool;
    fix_weights(me, it.hmm->name, ste, js, rep);
    ste.mix = std::move(me);
  }
}

}  // namespace ghtk
