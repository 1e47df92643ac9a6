#include "lattice/wordnet/bigram_net.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

// ARPA scores are log10; HLM multiplies the float read by ln 10 and keeps a
// float.
float natural_log(double log10) {
  return static_cast<float>(static_cast<float>(log10) * 2.30258509299404568402);
}

class ArpaReader {
 public:
  ArpaReader(const std::string& text, const std::string& origin) : origin_(origin) {
    size_t b = 0;
    while (b <= text.size()) {
      size_t e = text.find('\n', b);
      if (e == std::string::npos) e = text.size();
      if (b < text.size() || e > b) lines_.push_back(text.substr(b, e - b));
      b = e + 1;
    }
  }

  BackoffBigram read() {
    if (!seek("\\data\\", false))
      raise(3030, "HBuild: File specified is not a back-off bigram: " + origin_);
    std::vector<long> counts;
    while (next_ < lines_.size()) {
      const std::string& l = lines_[next_];
      int n = 0, k = 0;
      char sep = 0;
      if (std::sscanf(l.c_str(), "ngram %d%c%d", &n, &sep, &k) != 3) {
        if (counts.empty()) fail(8150, "ReadBoNGram: 1Gram count missing (" + l + ")");
        break;
      }
      ++next_;
      if (n != static_cast<int>(counts.size()) + 1 || k <= 0)
        fail(8150, strf("ReadBoNGram: %dGram count missing (%s)", static_cast<int>(counts.size()) + 1,
                        l.c_str()), next_);
      if (sep != '=') fail(8113, "ReadBoNGram: only text n-grams (ngram N=count) are supported", next_);
      counts.push_back(k);
    }
    // "\data\" as the last line: no count line at all.
    if (counts.empty()) fail(8150, "ReadBoNGram: 1Gram count missing (" + lines_.back() + ")", next_);
    if (counts.size() > 2)
      raise(3030, strf("ProcessBoBiGram: Not BiGram LM: Order = %d in %s",
                       static_cast<int>(counts.size()), origin_.c_str()));
    // The counts are the file's word: nothing is allocated by them before
    // the n-grams they announce have been read.
    read_unigrams(counts[0]);
    lm_.successors.resize(lm_.words.size());
    if (counts.size() == 2) read_bigrams(counts[1]);
    seek("\\end\\", true);
    return std::move(lm_);
  }

 private:
  [[noreturn]] void fail(int code, const std::string& what, size_t line) const {
    raise(code, strf("%s at line %d of %s", what.c_str(), static_cast<int>(line), origin_.c_str()));
  }
  [[noreturn]] void fail(int code, const std::string& what) const { fail(code, what, next_ + 1); }

  // Moves past the line equal to s.
  bool seek(const std::string& s, bool required) {
    while (next_ < lines_.size())
      if (lines_[next_++] == s) return true;
    if (required) raise(8150, "SyncStr: EOF searching for " + s + " in " + origin_);
    return false;
  }

  // The next non-blank line split into score, words and optional back-off.
  struct Entry {
    float prob;
    std::vector<std::string> words;
    std::optional<float> backoff;
  };
  Entry entry(int n) {
    while (next_ < lines_.size() && split_ws(lines_[next_]).empty()) ++next_;
    if (next_ >= lines_.size()) fail(8150, strf("ReadNGrams: %d-gram expected", n));
    const std::string& l = lines_[next_];
    size_t pos = 0;
    auto tok = parse_string(l, pos);
    auto p = tok ? parse_double(*tok) : std::nullopt;
    if (!p) fail(8150, strf("ReadNGrams: Float expected for %d-gram (%s)", n, l.c_str()));
    Entry e{natural_log(*p), {}, {}};
    for (int i = 0; i < n; ++i) {
      auto w = parse_string(l, pos);
      if (!w) fail(8150, strf("ReadNGrams: %d words expected (%s)", n, l.c_str()));
      e.words.push_back(*w);
    }
    if (auto b = parse_string(l, pos)) {
      auto v = parse_double(*b);
      if (!v) fail(8150, "ReadNGrams: Float expected for back-off weight (" + l + ")");
      e.backoff = natural_log(*v);
    }
    if (parse_string(l, pos)) fail(8150, "ReadNGrams: extra text after n-gram (" + l + ")");
    ++next_;
    return e;
  }

  void read_unigrams(long count) {
    seek("\\1-grams:", true);
    for (long g = 0; g < count; ++g) {
      Entry e = entry(1);
      if (!index_.emplace(e.words[0], static_cast<int>(g)).second)
        fail(8150, "ReadNGrams: Duplicate word (" + e.words[0] + ") in 1-gram list", next_);
      lm_.words.push_back(e.words[0]);
      lm_.unigram.push_back(e.prob);
      lm_.backoff.push_back(e.backoff);
    }
  }

  void read_bigrams(long count) {
    seek("\\2-grams:", true);
    std::vector<bool> done(lm_.words.size(), false);
    int last = -1;
    for (long g = 1; g <= count; ++g) {
      Entry e = entry(2);
      int ids[2];
      for (int i = 0; i < 2; ++i) {
        auto it = index_.find(e.words[i]);
        if (it == index_.end()) fail(8150, "ReadNGrams: Unseen word (" + e.words[i] + ") in 2Gram", next_);
        ids[i] = it->second;
      }
      if (!lm_.backoff[ids[0]])
        fail(8150, strf("ReadNGrams: Backoff weight not seen for %ldth 2Gram", g), next_);
      if (ids[0] != last) {
        if (done[ids[0]]) fail(8150, strf("ReadNGrams: %ldth 2Grams out of order", g), next_);
        if (last >= 0) done[last] = true;
        last = ids[0];
      }
      lm_.successors[ids[0]].emplace_back(ids[1], e.prob);
    }
    // HLM sorts each context's successors by word index (qsort: order of
    // equal indices is unspecified; repeated bigrams are not expected).
    for (auto& s : lm_.successors)
      std::stable_sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  }

  std::string origin_;
  std::vector<std::string> lines_;
  size_t next_ = 0;
  BackoffBigram lm_;
  std::unordered_map<std::string, int> index_;
};

}  // namespace

BackoffBigram parse_arpa_bigram(const std::string& text, const std::string& origin) {
  return ArpaReader(text, origin).read();
}

Lattice build_backoff_bigram(const BackoffBigram& lm, const Dictionary& dict,
                             const BigramNetOptions& opt) {
  const int nw = static_cast<int>(lm.words.size());
  bool has_enter = false, has_exit = false;
  for (const auto& w : lm.words) {
    has_enter |= w == opt.enter;
    has_exit |= w == opt.exit;
  }
  if (!has_enter) raise(3030, "ProcessBoBiGram: Bigram does not contain ENTER symbol " + opt.enter);
  if (!has_exit) raise(3030, "ProcessBoBiGram: Bigram does not contain EXIT symbol " + opt.exit);
  auto zapped = [&](int i) { return opt.zap_unknown && lm.words[i] == *opt.zap_unknown; };
  Lattice lat;
  lat.has_lm = true;
  lat.nodes.emplace_back();  // back-off node
  std::vector<int> node(nw, -1);
  auto link = [&](int s, int e, double l) {
    SlfLink k;
    k.start = s;
    k.end = e;
    k.lm = l;
    lat.links.push_back(k);
  };
  for (int i = 0; i < nw; ++i) {
    if (zapped(i)) continue;
    if (lm.words[i] != "!NULL" && !dict.find(lm.words[i]))
      raise(3031, "ProcessBoBiGram: Word " + lm.words[i] + " in LM not in WordList");
    node[i] = static_cast<int>(lat.nodes.size());
    lat.nodes.emplace_back();
    lat.nodes.back().word = lm.words[i];
    if (lm.words[i] != opt.enter) link(0, node[i], lm.unigram[i]);
  }
  for (int i = 0; i < nw; ++i) {
    if (zapped(i) || lm.words[i] == opt.exit) continue;
    link(node[i], 0, lm.backoff[i].value_or(0.0f));
    for (const auto& [to, prob] : lm.successors[i])
      if (!zapped(to) && lm.words[to] != opt.enter) link(node[i], node[to], prob);
  }
  return lat;
}

}  // namespace ghtk
