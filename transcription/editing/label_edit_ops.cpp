// The HLEd edit operations on one label list, following HTK's rules for
// matching (IT strips triphone contexts in CH/FI/DE/RE), contexts at the
// ends of a list (the SB sentence marker) and times of new labels.
#include <algorithm>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "transcription/editing/label_edit.h"

namespace ghtk {

namespace {
constexpr size_t kMaxLabelName = 1024;  // HTK's MAXSTRLEN
}  // namespace

namespace {

std::string tri_stripped(std::string s) {
  size_t minus = s.find('-');
  if (minus != std::string::npos) s.erase(0, minus + 1);
  size_t plus = s.rfind('+');
  if (plus != std::string::npos) s.erase(plus);
  return s;
}

bool contains(const std::vector<std::string>& v, const std::string* s) {
  return s && std::find(v.begin(), v.end(), *s) != v.end();
}

// Parts of an "A_B_C" label.
std::vector<std::string> underscore_parts(const std::string& s) {
  std::vector<std::string> parts;
  size_t b = 0;
  while (true) {
    size_t u = s.find('_', b);
    parts.push_back(s.substr(b, u == std::string::npos ? std::string::npos : u - b));
    if (u == std::string::npos) return parts;
    b = u + 1;
  }
}

}  // namespace

bool LabelEditor::same(const std::string& a, const std::string& b) const {
  return tri_strip_ ? tri_stripped(a) == tri_stripped(b) : a == b;
}

bool LabelEditor::in_list(const std::string* id, const std::vector<std::string>& list) const {
  if (!id) return false;
  for (const std::string& x : list)
    if (same(*id, x)) return true;
  return false;
}

const std::vector<std::string>* LabelEditor::context_arg(const std::string& arg) const {
  return arg == "*" ? nullptr : &script_.context(arg);
}

// HTK's InContext: names[i] is item, its neighbours are in the contexts;
// beyond either end the sentence marker (SB) stands in.
bool LabelEditor::in_context(const std::vector<std::string>& names, size_t i,
                             const std::vector<std::string>* lc,
                             const std::vector<std::string>* rc, const std::string& item) const {
  if (!same(names[i], item)) return false;
  const std::string* marker = script_.sent_marker ? &*script_.sent_marker : nullptr;
  const std::string* left = i == 0 ? marker : &names[i - 1];
  const std::string* right = i + 1 == names.size() ? marker : &names[i + 1];
  if (lc && !in_list(left, *lc)) return false;
  if (rc && !in_list(right, *rc)) return false;
  return true;
}

int LabelEditor::change(List& ll, const EditCmd& cmd) {
  // A run of CH commands acts at once: all match against the list as it
  // was before the first of them.
  if (!change_base_) {
    change_base_.emplace();
    for (int id : ll) change_base_->push_back(pool_[id].name);
  }
  const auto* lc = context_arg(cmd.args[1]);
  const auto* rc = context_arg(cmd.args[3]);
  int count = 0;
  for (size_t i = 0; i < ll.size() && i < change_base_->size(); ++i)
    if (in_context(*change_base_, i, lc, rc, cmd.args[2])) {
      pool_[ll[i]].name = cmd.args[0];
      ++count;
    }
  return count;
}

void LabelEditor::find(const List& ll, const EditCmd& cmd) {
  const auto* lc = context_arg(cmd.args[0]);
  const auto* rc = context_arg(cmd.args[2]);
  std::vector<std::string> names;
  for (int id : ll) names.push_back(pool_[id].name);
  for (size_t i = 0; i < names.size(); ++i)
    if (in_context(names, i, lc, rc, cmd.args[1])) ++find_counts_[cmd.find_index];
}

int LabelEditor::replace(List& ll, const EditCmd& cmd) {
  if (cmd.args.empty()) return 0;
  std::vector<std::string> from(cmd.args.begin() + 1, cmd.args.end());
  int count = 0;
  for (int id : ll)
    if (in_list(&pool_[id].name, from)) {
      pool_[id].name = cmd.args[0];
      ++count;
    }
  return count;
}

int LabelEditor::remove(List& ll, const EditCmd& cmd) {
  size_t before = ll.size();
  ll.erase(std::remove_if(ll.begin(), ll.end(),
                          [&](int id) { return in_list(&pool_[id].name, cmd.args); }),
           ll.end());
  return static_cast<int>(before - ll.size());
}

int LabelEditor::merge(List& ll, const EditCmd& cmd) {
  if (cmd.args.size() < 2) return 0;
  size_t k = cmd.args.size() - 1;
  int count = 0;
  for (size_t i = 0; i < ll.size(); ++i) {
    bool match = i + k <= ll.size();
    for (size_t j = 0; match && j < k; ++j) match = pool_[ll[i + j]].name == cmd.args[j + 1];
    if (!match) continue;
    Node& first = pool_[ll[i]];
    first.name = cmd.args[0];
    first.end = pool_[ll[i + k - 1]].end;
    ll.erase(ll.begin() + static_cast<long>(i) + 1, ll.begin() + static_cast<long>(i + k));
    ++count;
  }
  return count;
}

void LabelEditor::sort(List& ll) {
  for (size_t i = 0; i < ll.size(); ++i) {
    size_t sw = i;
    for (size_t j = i + 1; j < ll.size(); ++j) {
      const Node& a = pool_[ll[j]];
      const Node& b = pool_[ll[sw]];
      if (a.start < b.start || (a.start == b.start && a.end < b.end)) sw = j;
    }
    std::swap(ll[i], ll[sw]);
  }
}

int LabelEditor::fill_gaps(List& ll, const std::string& fill) {
  int count = 0;
  for (size_t i = 0; i + 1 < ll.size(); ++i) {
    double gap_start = pool_[ll[i]].end, gap_end = pool_[ll[i + 1]].start;
    if (gap_end - gap_start > opt_.min_gap) {
      int n = new_node(fill, gap_start, gap_end);
      ll.insert(ll.begin() + static_cast<long>(i) + 1, n);
      ++count;
    }
  }
  return count;
}

int LabelEditor::insert_sil(List& ll, const EditCmd& cmd) {
  if (ll.empty()) return 0;
  double s = pool_[ll.front()].start, e = pool_[ll.back()].end;
  int a = new_node(cmd.args[0], s, s);
  ll.insert(ll.begin(), a);
  ll.push_back(new_node(cmd.args[1], e, e));
  return 2;
}

int LabelEditor::expand(List& ll) {
  int count = 0;
  for (size_t i = 0; i < ll.size(); ++i) {
    std::string name = pool_[ll[i]].name;
    std::vector<std::string> parts;
    if (opt_.dict) {
      const auto* prons = opt_.dict->find(name);
      if (!prons) raise(1232, "NumParts: Cannot find word " + name + " in dictionary");
      if (prons->front().units.empty())
        raise(1232, "NumParts: Word " + name + " does not have valid pronunciation");
      parts = prons->front().units;
    } else {
      parts = underscore_parts(name);
    }
    if (parts.size() < 2 && !opt_.dict) continue;
    double dur = (pool_[ll[i]].end - pool_[ll[i]].start) / static_cast<double>(parts.size());
    Node& first = pool_[ll[i]];
    first.name = parts[0];  // aux labels stay with the first part
    first.end = first.start + dur;
    for (size_t k = 1; k < parts.size(); ++k) {
      double st = pool_[ll[i]].end;
      int n = new_node(parts[k], st, st + dur);
      ll.insert(ll.begin() + static_cast<long>(++i), n);
      ++count;
    }
  }
  return count;
}

// LC/RC/TC. The first label gets a right context only when a boundary
// label st is given, the last a left context only when en is given (HTK).
int LabelEditor::triphonise(List& ll, bool left, bool right, const std::string* st,
                            const std::string* en) {
  std::vector<std::string> names;
  for (int id : ll) names.push_back(pool_[id].name);
  auto bound = [&](const std::string* s) { return contains(script_.non_bounds, s); };
  auto word_bound = [&](const std::string* s) { return contains(script_.word_bounds, s); };
  auto left_of = [&](size_t i) -> const std::string* {
    for (size_t j = i; j-- > 0;)
      if (!bound(&names[j])) return &names[j];
    return nullptr;
  };
  auto right_of = [&](size_t i) -> const std::string* {
    for (size_t j = i + 1; j < names.size(); ++j)
      if (!bound(&names[j])) return &names[j];
    return nullptr;
  };
  int count = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& centre = names[i];
    const std::string *lid, *rid;
    if (i == 0) {
      lid = left ? st : nullptr;
      rid = right && st ? right_of(i) : nullptr;
    } else if (i + 1 == names.size()) {
      lid = left && en ? left_of(i) : nullptr;
      rid = right ? en : nullptr;
    } else {
      lid = left ? left_of(i) : nullptr;
      rid = right ? right_of(i) : nullptr;
    }
    if (word_bound(lid) || word_bound(&centre)) lid = nullptr;
    if (word_bound(rid) || word_bound(&centre)) rid = nullptr;
    std::string tri = (lid ? *lid + "-" : "") + centre + (rid ? "+" + *rid : "");
    // HTK builds the name in a MAXSTRLEN (1024) buffer and overflows it
    // (repeated TC grows names threefold each time); we stop instead.
    if (tri.size() >= kMaxLabelName)
      raise(1232, strf("TriPhonise: context label name longer than %zu characters (%.40s...)",
                       kMaxLabelName - 1, tri.c_str()));
    if (tri != centre) ++count;
    pool_[ll[i]].name = tri;
  }
  return count;
}

}  // namespace ghtk
