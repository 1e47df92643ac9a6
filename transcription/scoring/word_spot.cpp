// HResults -w: word spotting scores (hits and false alarms ranked by score,
// NIST figure of merit, ROC hit rates), with HTK's float arithmetic.
#include <algorithm>

#include "htkio/base/error.h"
#include "htkio/base/log_math.h"
#include "htkio/base/strings.h"
#include "transcription/scoring/scorer.h"

namespace ghtk {

namespace {

constexpr int kSpotWidth = 66;

// HTK's AuxLabEndTime: a level-`level` label spans to the end of the last
// label before the next one that has a name at that level.
int64_t level_end(const LabelList& ll, size_t i, int level) {
  size_t p = i;
  auto has = [&](size_t k) {
    return level == 0 || (ll.labels[k].aux_names.size() >= static_cast<size_t>(level) &&
                           !ll.labels[k].aux_names[level - 1].empty());
  };
  while (level != 0 && p + 1 < ll.labels.size() && !has(p + 1)) ++p;
  return ll.labels[p].end;
}

bool at_level(const Label& l, int level) {
  return level == 0 ||
         (l.aux_names.size() >= static_cast<size_t>(level) && !l.aux_names[level - 1].empty());
}

}  // namespace

void ResultsScorer::match_spot(const std::string& rec_name, const Transcription& rec,
                               const LabelList& ref) {
  LabelList test = rec.first();
  normalise(test, opt_.test_level);
  if (test.labels.empty()) {
    out_.warning(3330, "MatchSpotFile: Test Output File " + rec_name + " is Empty");
    return;
  }
  double t1 = ref.labels.empty() ? 0.0 : static_cast<double>(ref.labels.back().end);
  double t2 = static_cast<double>(test.labels.back().end);
  if (t1 < 0.0 || t2 < 0.0) {
    out_.warning(3333, "MatchSpotFiles: Final times missing from label files");
    return;
  }
  total_dur_ += std::max(t1, t2);
  for (const Label& l : ref.labels) {
    if (!at_level(l, opt_.ref_level)) continue;
    int j = index_of(id_of(opt_.ref_level == 0 ? l.name : l.aux_names[opt_.ref_level - 1]));
    if (j != 0) ++key_occs_[j - 1];
  }
  for (size_t i = 0; i < test.labels.size(); ++i) {
    const Label& l = test.labels[i];
    if (!at_level(l, opt_.test_level)) continue;
    int64_t end = level_end(test, i, opt_.test_level);
    // HTK compares the primary names and times, whatever the levels.
    bool hit = false;
    for (size_t k = 0; k < ref.labels.size() && !hit; ++k) {
      const Label& r = ref.labels[k];
      if (!at_level(r, opt_.ref_level)) continue;
      double mid = (static_cast<double>(r.start) +
                    static_cast<double>(level_end(ref, k, opt_.ref_level))) / 2.0;
      hit = l.name == r.name && static_cast<double>(l.start) <= mid &&
            static_cast<double>(end) >= mid;
    }
    float score = static_cast<float>(l.score.value_or(0.0));
    if (score < LZEROF) raise(3333, strf("AddSpot: score %f too small to store", score));
    int idx = index_of(id_of(l.name));
    if (idx == 0) {
      ++non_keys_;
      continue;
    }
    auto& list = spots_[idx - 1];
    auto pos = std::find_if(list.begin(), list.end(), [&](const Spot& s) { return score >= s.score; });
    list.insert(pos, Spot{score, hit});
  }
}

float ResultsScorer::hit_rate(int idx, int fa_per_hour) const {
  float unit = static_cast<float>(opt_.fa_time_unit);
  float xn = static_cast<float>((static_cast<float>(fa_per_hour) * total_dur_) /
                                (1.0e7 * unit * 3600.0) + 0.5);
  int n1 = static_cast<int>(xn), n2 = n1 + 1;
  if (n2 > fom_n_ + 1) raise(3333, strf("GetHitRate: n2 [%d] > fomN+1 [%d+1]", n2, fom_n_));
  float a = xn - static_cast<float>(n1);
  const auto& row = fom_tab_[idx];
  float y1;
  if (n1 > 0) y1 = row[n1];
  else if (n2 < fom_n_ + 1) y1 = static_cast<float>(row[n2] * 2.0 - row[n2 + 1]);
  else y1 = row[n2];
  float y2 = row[n2];
  float hitr = static_cast<float>((y2 * a + y1 * (1.0 - a)) * 100.0);
  return hitr > 0.0f ? hitr : 0.0f;
}

float ResultsScorer::fom(int idx) const {
  float unit = static_cast<float>(opt_.fa_time_unit);
  float ten_t = static_cast<float>(total_dur_ / (1.0e6 * unit * 3600.0));
  float sum = 0.0f;
  for (int i = 1; i <= fom_n_; ++i) sum += fom_tab_[idx][i];
  sum += fom_tab_[idx][fom_n_ + 1] * fom_a_;
  return (sum / ten_t) * 100;
}

void ResultsScorer::print_spot_stats() {
  int kn = static_cast<int>(list_ids_.size());
  float unit = static_cast<float>(opt_.fa_time_unit);
  float t = static_cast<float>(total_dur_ / (1.0e7 * unit * 3600.0));
  fom_n_ = static_cast<int>(10.0 * t + 0.49999);
  fom_a_ = static_cast<float>(10.0 * t - static_cast<float>(fom_n_));
  fom_tab_.assign(kn + 2, std::vector<float>(fom_n_ + 2, 0.0f));
  for (int k = 1; k <= kn; ++k) {
    float occs = static_cast<float>(key_occs_[k - 1]);
    auto rate = [&](int count) { return occs > 0.0f ? static_cast<float>(count) / occs : 0.0f; };
    int count = 0, fa = 0;
    for (const Spot& s : spots_[k - 1]) {
      if (fa >= fom_n_ + 1) break;
      if (s.hit) ++count;
      else fom_tab_[k][++fa] = rate(count);
    }
    while (fa < fom_n_ + 1) fom_tab_[k][++fa] = rate(count);
  }
  for (int i = 1; i <= fom_n_ + 1; ++i) {
    float sum = 0.0f;
    int occ = 0;
    for (int k = 1; k <= kn; ++k)
      if (key_occs_[k - 1] > 0) {
        sum += fom_tab_[k][i] * key_occs_[k - 1];
        occ += key_occs_[k - 1];
      }
    if (occ == 0) raise(3333, strf("CalcGlobalFOM: zero total occurrences for fa %d", i));
    fom_tab_[kn + 1][i] = sum / static_cast<float>(occ);
  }
  auto rates = [&](int idx) {
    std::string s;
    for (int fa = 0; fa <= 10; ++fa) {
      float hr = hit_rate(idx, fa);
      s += hr < 100.0f ? strf("%5.1f", hr) : std::string(" 100.");
    }
    return s + "\n";
  };
  if (opt_.full) {
    if (!header_printed_) print_header();
    print_bar(kSpotWidth, '-', "ROC Information");
    std::string s = strf("\n%13s:", "KeyWord");
    for (int fa = 0; fa <= 10; ++fa) s += strf("%5d", fa);
    s += "\n";
    for (int k = 1; k <= kn; ++k) s += strf("%13s:", name_of(list_ids_[k - 1]).c_str()) + rates(k);
    s += strf("%13s:", "Overall") + rates(kn + 1);
    out_.print(s);
  }
  if (!header_printed_) print_header();
  print_bar(kSpotWidth, '-', "Figures of Merit");
  std::string s = strf("\n%13s: %8s %8s %8s %8s\n", "KeyWord", "#Hits", "#FAs", "#Actual", "FOM");
  int tot_occ = 0, tot_hit = 0, tot_fa = 0;
  for (int k = 1; k <= kn; ++k) {
    int hits = 0, fas = 0;
    for (const Spot& sp : spots_[k - 1]) (sp.hit ? hits : fas)++;
    tot_hit += hits;
    tot_fa += fas;
    int actual = key_occs_[k - 1];
    tot_occ += actual;
    s += strf("%13s: %8d %8d %8d %8.2f\n", name_of(list_ids_[k - 1]).c_str(), hits, fas, actual,
              actual > 0 ? fom(k) : 0.0);
  }
  s += strf("%13s: %8d %8d %8d %8.2f\n", "Overall", tot_hit, tot_fa, tot_occ,
            tot_occ > 0 ? fom(kn + 1) : 0.0);
  s += "\n";
  if (non_keys_ > 0) s += strf(" %d non keywords found in test files", non_keys_);
  out_.print(s);
  print_bar(kSpotWidth, '-', "");
}

}  // namespace ghtk
