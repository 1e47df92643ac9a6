#include "transcription/statistics/label_stats.h"

#include <algorithm>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

LabelStats::LabelStats(const LabelInventory& inv, const LabelStatsOptions& opt)
    : opt_(opt), bigrams_(opt.hash_size) {
  phys_.push_back({"!NULL", 0});
  for (const std::string& p : inv.physical) phys_.push_back({p, 0});
  std::vector<Logical> labs;
  for (size_t i = 0; i < inv.logical.size(); ++i) {
    Logical l;
    l.name = inv.logical[i];
    l.physical = inv.physical_of[i] + 1;
    labs.push_back(l);
  }
  // The start label first, the end label last, the rest in strcmp order.
  auto rank = [&](const std::string& n) { return n == opt_.enter ? 0 : n == opt_.exit ? 2 : 1; };
  std::stable_sort(labs.begin(), labs.end(), [&](const Logical& a, const Logical& b) {
    if (rank(a.name) != rank(b.name)) return rank(a.name) < rank(b.name);
    return a.name < b.name;
  });
  Logical null_label;
  null_label.name = "!NULL";
  lab_.push_back(null_label);
  lab_.insert(lab_.end(), labs.begin(), labs.end());
  for (int i = 1; i < static_cast<int>(lab_.size()); ++i) index_[lab_[i].name] = i;
  enter_ = index_of(opt_.enter);
  exit_ = index_of(opt_.exit);
}

int LabelStats::index_of(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? 0 : it->second;
}

// HTK's GatherStats: a leading start label and a trailing end label are
// the sentence's own; every sentence counts one start and one end.
void LabelStats::add(const LabelList& ll) {
  const auto& labs = ll.labels;
  if (labs.empty()) return;
  size_t st = labs.front().name == opt_.enter ? 1 : 0;
  size_t en = labs.back().name == opt_.exit ? labs.size() - 1 : labs.size();
  int prev = enter_;
  ++lab_[enter_].count;
  for (size_t i = st; i < en; ++i) {
    const int lab = index_of(labs[i].name);
    Logical& l = lab_[lab];
    const float dur = static_cast<float>(static_cast<float>(labs[i].end - labs[i].start) / 10000.0);
    ++l.count;
    l.sum_dur += dur;
    l.min_dur = std::min(l.min_dur, dur);
    l.max_dur = std::max(l.max_dur, dur);
    ++phys_[l.physical].count;
    if (opt_.bigram && lab != enter_ && lab != exit_) {
      bigrams_.add(lab, prev);
      prev = lab;
    }
  }
  if (opt_.bigram) bigrams_.add(exit_, prev);
  ++lab_[exit_].count;
}

std::string LabelStats::durations() const {
  std::string s = "\nDuration Statistics:\n       Label   Count  AveDur  MinDur  MaxDur\n";
  for (size_t i = 1; i < lab_.size(); ++i) {
    const Logical& l = lab_[i];
    s += strf("%12s %7d", l.name.c_str(), l.count);
    if (l.count > 0 && static_cast<int>(i) != enter_ && static_cast<int>(i) != exit_) {
      s += strf("%8.1f", l.sum_dur / static_cast<float>(l.count));
      s += l.min_dur < 1e30f ? strf("%8.1f", l.min_dur) : strf("%8s", "---");
      s += strf("%8.1f", l.max_dur);
    }
    s += "\n";
  }
  return s + "\n";
}

// HTK sorts by count, ties by descending list position (HTK's qsort, a
// merge sort, keeps the table order of ties beyond that); the printouts
// list the counts up to their limit.
template <class Entry>
std::vector<const Entry*> LabelStats::by_count(const std::vector<Entry>& table) const {
  std::vector<const Entry*> v;
  for (size_t i = 1; i < table.size(); ++i) v.push_back(&table[i]);
  std::stable_sort(v.begin(), v.end(), [&](const Entry* a, const Entry* b) {
    if (a->count != b->count) return a->count < b->count;
    return index_of(a->name) > index_of(b->name);
  });
  return v;
}

std::string LabelStats::logical_counts(int limit) const {
  const std::vector<const Logical*> v = by_count(lab_);
  std::string s = "\nLogical Model Counts:\n       Label   LCount   PCount\n";
  for (const Logical* l : v) {
    if (l->count > limit) break;
    s += strf("%12s %8d %8d\n", l->name.c_str(), l->count, phys_[l->physical].count);
  }
  return s;
}

std::string LabelStats::physical_counts(int limit) const {
  const std::vector<const Physical*> v = by_count(phys_);
  std::string s = "\nPhysical Model Counts:\n       Label   PCount\n";
  for (const Physical* p : v) {
    if (p->count > limit) break;
    s += strf("%12s %8d\n", p->name.c_str(), p->count);
  }
  return s;
}

std::string LabelStats::covering_list() const {
  std::string s;
  for (size_t i = 1; i < lab_.size(); ++i)
    if (lab_[i].count > 0) s += lab_[i].name + "\n";
  return s;
}

}  // namespace ghtk
