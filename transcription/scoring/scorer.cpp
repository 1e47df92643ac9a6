// HResults scoring: label normalisation (equivalences, case), choosing the
// best of N alternatives, accumulating global, speaker and confusion
// statistics as HTK's HResults does.
#include "transcription/scoring/scorer.h"

#include <algorithm>
#include <cctype>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {
// HResults -T flags, as HTK's.
constexpr int kTraceAlternatives = 2;  // errors of each alternative (-d)
constexpr int kTraceSpeakers = 4;      // speaker names found by -k
}  // namespace

std::vector<std::string> parse_label_list(const std::string& text) {
  std::vector<std::string> out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    auto words = split_ws(std::string_view(text).substr(pos, nl - pos));
    if (!words.empty()) out.push_back(words[0]);
    pos = nl + 1;
  }
  return out;
}

ResultsScorer::ResultsScorer(const ScoringOptions& options, const std::vector<std::string>& labels,
                             Reporter& out)
    : opt_(options), out_(out) {
  null_id_ = id_of(opt_.null_name);
  for (const std::string& l : labels) {
    int id = id_of(l);
    list_ids_.push_back(id);
    list_index_[id] = static_cast<int>(list_ids_.size());  // a repeated label keeps its last index
  }
  size_t n = list_ids_.size();
  if (opt_.phone_stats) {
    if (n > 200) raise(3332, "InitConMat: Confusion matrix would be too large");
    con_.assign(n, std::vector<int>(n, 0));
    con_del_.assign(n, 0);
    con_ins_.assign(n, 0);
  }
  if (opt_.word_spot) {
    spots_.assign(n, {});
    key_occs_.assign(n, 0);
  }
  if (opt_.full && !opt_.word_spot && !opt_.nist_format) print_bar(htk_width_, '-', "Sentence Scores");
  if (!opt_.nist_format && opt_.speaker_mask) htk_width_ += 11;
}

ResultsScorer::~ResultsScorer() = default;

void ResultsScorer::add_rec_id(const std::string& id) {
  if (rec_ids_.size() < 5) rec_ids_.push_back(id);
}

int ResultsScorer::id_of(const std::string& name) {
  auto [it, added] = ids_.emplace(name, static_cast<int>(names_.size()));
  if (added) {
    names_.push_back(name);
    list_index_.push_back(0);
  }
  return it->second;
}

int ResultsScorer::index_of(int id) const {
  int i = list_index_[id];
  if (i == 0 && !opt_.word_spot)
    raise(3331, strf("Index: Label %s not in list[%d of %d]", names_[id].c_str(), i,
                     static_cast<int>(list_ids_.size())));
  return i;
}

namespace {

// The label name at a level (0 = primary), or nullptr when the label has
// none there. L is Label or const Label.
template <class L>
auto level_name(L& l, int level) -> decltype(&l.name) {
  if (level == 0) return &l.name;
  if (static_cast<size_t>(level) > l.aux_names.size() || l.aux_names[level - 1].empty())
    return nullptr;
  return &l.aux_names[level - 1];
}

}  // namespace

void ResultsScorer::normalise(LabelList& ll, int level) {
  // HTK keeps its -e list newest first, so later pairs are applied first.
  for (auto e = opt_.equivalences.rbegin(); e != opt_.equivalences.rend(); ++e)
    for (Label& l : ll.labels)
      if (std::string* n = level_name(l, level); n && *n == e->second) *n = e->first;
  if (opt_.ignore_case)
    for (Label& l : ll.labels)
      if (std::string* n = level_name(l, level))
        for (char& c : *n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
}

std::vector<int> ResultsScorer::symbols(const LabelList& ll, int level) {
  std::vector<int> out;
  for (const Label& l : ll.labels) {
    const std::string* n = level_name(l, level);
    if (n) out.push_back(id_of(*n));
  }
  return out;
}

void ResultsScorer::match(const std::string& rec_name, const std::string& lab_name,
                          const Transcription& rec, const Transcription& ref) {
  LabelList r = ref.first();
  if (r.labels.empty()) {
    out_.warning(3330, "MatchFiles: Reference Transcription File " + rec_name + " is Empty");
    return;
  }
  normalise(r, opt_.ref_level);
  if (opt_.word_spot) match_spot(rec_name, rec, r);
  else match_rec(rec_name, lab_name, rec, symbols(r, opt_.ref_level));
}

void ResultsScorer::match_rec(const std::string& rec_name, const std::string& lab_name,
                              const Transcription& rec, const std::vector<int>& ref) {
  size_t n = std::min(rec.alternatives.size(), static_cast<size_t>(opt_.max_depth));
  std::vector<int> best;
  AlignCounts best_counts;
  bool found = false;
  for (size_t i = 0; i < n; ++i) {
    LabelList t = rec.alternatives[i];
    if (t.labels.empty()) {
      out_.warning(3330, strf("MatchRecFiles: Test Output List %s(%d) is Empty", rec_name.c_str(),
                              static_cast<int>(i + 1)));
      break;
    }
    normalise(t, opt_.test_level);
    std::vector<int> test = symbols(t, opt_.test_level);
    AlignCounts c = Alignment(ref, test, null_id_, opt_.nist_align).counts();
    if (!found || c.errors() < best_counts.errors()) {
      found = true;
      best_counts = c;
      best = std::move(test);
    }
    if (out_.tracing(kTraceAlternatives)) {
      if (i == 0) out_.printf("%s:", base_name(rec_name).c_str());
      out_.printf(" %2d", c.errors());
    }
  }
  if (!found) return;
  if (out_.tracing(kTraceAlternatives)) out_.print("\n");
  bool error = record(best_counts, rec_name);
  if (opt_.full) print_file(base_name(rec_name), best_counts);
  if ((opt_.aligned && error) || opt_.phone_stats) {
    Alignment a(ref, best, null_id_, opt_.nist_align);
    if (opt_.aligned && error) print_aligned(lab_name, rec_name, a, ref, best);
    if (opt_.phone_stats) collect(a, ref, best);
  }
}

bool ResultsScorer::record(const AlignCounts& c, const std::string& rec_name) {
  del_ += c.del;
  ins_ += c.ins;
  sub_ += c.sub;
  hits_ += c.hit;
  nsyms_ += c.hit + c.del + c.sub;
  ++nphr_;
  bool error = c.errors() != 0;
  if (!error) ++phrcor_;
  if (opt_.speaker_mask) {
    std::string spk;
    if (out_.tracing(kTraceSpeakers)) out_.printf("Finding speaker for %s ", rec_name.c_str());
    if (!mask_match(*opt_.speaker_mask, rec_name, &spk)) {
      ++speaker_fails_;
    } else {
      if (out_.tracing(kTraceSpeakers)) out_.printf(":speaker is %s\n", spk.c_str());
      Speaker& s = speakers_[spk];
      s.del += c.del;
      s.ins += c.ins;
      s.sub += c.sub;
      s.hit += c.hit;
      s.nsyms += c.hit + c.del + c.sub;
      ++s.nphr;
      if (!error) ++s.phrcor;
    }
  }
  return error;
}

void ResultsScorer::collect(const Alignment& a, const std::vector<int>& ref,
                            const std::vector<int>& test) {
  // HTK walks the path backwards: the first label missing from the list
  // that it meets (and reports) is the last one.
  auto path = a.path();
  for (auto s = path.rbegin(); s != path.rend(); ++s) {
    switch (s->dir) {
      case AlignDir::Diag: {
        int r = ref[s->ref_index], t = test[s->test_index];
        if (r == null_id_ || t == null_id_) break;
        int ri = index_of(r);
        int ti = index_of(t);
        ++con_[ri - 1][ti - 1];
        break;
      }
      case AlignDir::Vert:
        if (ref[s->ref_index] != null_id_) ++con_del_[index_of(ref[s->ref_index]) - 1];
        break;
      case AlignDir::Hor:
        if (test[s->test_index] != null_id_) ++con_ins_[index_of(test[s->test_index]) - 1];
        break;
      case AlignDir::Nil: break;
    }
  }
}

void ResultsScorer::finish(int files, bool limit_reached) {
  if (limit_reached) out_.printf("\n** HResults terminated after %d files **\n\n", files);
  if (files == 0) {
    out_.print("No transcriptions found\n");
    return;
  }
  if (opt_.word_spot) print_spot_stats();
  else print_global();
}

}  // namespace ghtk
