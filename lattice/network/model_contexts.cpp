#include "lattice/network/model_contexts.h"

#include <algorithm>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

std::string base_phone(const std::string& logical) {
  const size_t dash = logical.find('-');
  std::string s = dash == std::string::npos ? logical : logical.substr(dash + 1);
  const size_t plus = s.rfind('+');
  if (plus != std::string::npos) s.resize(plus);
  return s;
}

ModelContexts::ModelContexts(const ModelLookup& lookup, const NetworkOptions& opt)
    : lookup_(lookup), opt_(opt) {}

ModelContexts::ModelContexts(const ModelLookup& lookup, const NetworkOptions& opt,
                             const std::vector<std::string>& logical,
                             const std::vector<std::string>& label_order)
    : lookup_(lookup), opt_(opt) {
  define(logical, label_order);
}

// HTK's DefineContexts. Its context numbers follow the order of its label
// records (their addresses), i.e. the order the names were first read.
void ModelContexts::define(const std::vector<std::string>& logical,
                           const std::vector<std::string>& label_order) {
  std::unordered_map<std::string, int> rank;
  for (const auto& n : label_order) rank.emplace(n, static_cast<int>(rank.size()));
  std::vector<std::string> contexts;
  auto add_context = [&](const std::string& c) {
    rank.emplace(c, static_cast<int>(rank.size()));
    if (std::find(contexts.begin(), contexts.end(), c) == contexts.end()) contexts.push_back(c);
  };
  std::unordered_set<std::string> names(logical.begin(), logical.end()), variant;
  for (const auto& m : logical) {
    const size_t dash = m.find('-'), plus = m.find('+');
    if (dash != std::string::npos) add_context(m.substr(0, dash)), has_left_ = true;
    if (plus != std::string::npos) add_context(m.substr(plus + 1)), has_right_ = true;
    // A base phone is context independent when no other name strips to it.
    const std::string base = base_phone(m);
    if (base != m || !names.count(base)) variant.insert(base);
  }
  for (const auto& m : logical)
    if (!variant.count(base_phone(m))) independent_.insert(base_phone(m));
  std::sort(contexts.begin(), contexts.end(),
            [&](const std::string& a, const std::string& b) { return rank[a] < rank[b]; });
  for (const auto& c : contexts) {
    number_[c] = static_cast<int>(names_.size());
    names_.push_back(c);
  }
  for (const auto& m : logical) {
    if (context(m) != 0) continue;
    if (!independent(m))
      raise(8230, "DefineContexts: Context free models must be context independent (" + m + ")");
    free_.insert(m);
  }
}

int ModelContexts::context(const std::string& phone) const {
  if (num_contexts() == 0) return 0;
  const std::string base = base_phone(phone);
  auto it = number_.find(base);
  if (it != number_.end()) return it->second;
  if (free_.count(base)) return xc_ > 0 || !opt_.cf_word_boundary ? -1 : 0;
  return 0;
}

bool ModelContexts::independent(const std::string& phone) const {
  return num_contexts() == 0 || independent_.count(phone) > 0;
}

const std::string& ModelContexts::name(int c) const {
  if (c < 0 || c > num_contexts())
    raise(8290, strf("ContextName: Context %d not defined (-1..%d)", c, num_contexts()));
  return names_[c];
}

ModelContexts::Model ModelContexts::lookup(const std::string& logical) const {
  Model m;
  if (!lookup_(logical, &m.hmm, &m.tee)) m.hmm = -1;
  return m;
}

ModelContexts::Model ModelContexts::find(int lc, const std::string& phone, int rc) const {
  const bool left_bi = opt_.force_left_bi, right_bi = opt_.force_right_bi;
  std::string want = phone;
  if (!opt_.allow_cxt_exp || (lc <= 0 && rc <= 0) || independent(phone))
    want = phone;
  else if ((lc == 0 || right_bi || !has_left_) && rc > 0 && !left_bi)
    want = phone + "+" + name(rc);
  else if ((rc == 0 || left_bi || !has_right_) && lc > 0 && !right_bi)
    want = name(lc) + "-" + phone;
  else if (!left_bi && !right_bi)
    want = name(lc) + "-" + phone + "+" + name(rc);
  Model m = lookup(want);
  // Then the phone itself, unless every forcing setting forbids it.
  const bool may_fall_back = (lc == 0 && rc == 0) || !opt_.force_cxt_exp || lc == 0 || !left_bi ||
                             rc == 0 || !right_bi;
  if (m.hmm < 0 && may_fall_back) m = lookup(phone);
  return m;
}

ModelContexts::Model ModelContexts::get(int lc, const std::string& phone, int rc) const {
  Model m = find(lc, phone, rc);
  if (m.hmm < 0)
    raise(8231, "GetHCIModel: Cannot find hmm [" + (lc > 0 ? name(lc) : std::string("???")) + "-]" +
                    phone + "[+" + (rc > 0 ? name(rc) : std::string("???")) + "]");
  return m;
}

int ModelContexts::left_of(const std::vector<std::string>& units, int pos, int edge) const {
  for (int i = pos - 1; i >= 0; --i) {
    const int c = context(units[i]);
    if (c >= 0) return c;
  }
  return edge;
}

int ModelContexts::right_of(const std::vector<std::string>& units, int pos, int edge) const {
  for (int i = pos + 1; i < static_cast<int>(units.size()); ++i) {
    const int c = context(units[i]);
    if (c >= 0) return c;
  }
  return edge;
}

bool ModelContexts::closed(const Dictionary& dict) const {
  for (const auto& w : dict.words())
    for (const auto& p : *dict.find(w))
      for (const auto& u : p.units)
        if (lookup(u).hmm < 0) return false;
  return true;
}

bool ModelContexts::internal(const Dictionary& dict) const {
  for (const auto& w : dict.words())
    for (const auto& p : *dict.find(w))
      for (int i = 0; i < static_cast<int>(p.units.size()); ++i) {
        const int lc = std::max(left_of(p.units, i, 0), 0);
        const int rc = std::max(right_of(p.units, i, 0), 0);
        if (find(lc, p.units[i], rc).hmm < 0) return false;
      }
  return true;
}

}  // namespace ghtk
