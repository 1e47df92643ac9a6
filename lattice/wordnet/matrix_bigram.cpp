#include "lattice/wordnet/matrix_bigram.h"

#include <algorithm>
#include <cmath>

#include "htkio/base/error.h"
#include "htkio/base/log_math.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

// One row's probabilities ("p" or "p*count" items); error names the line.
// A row longer than max_items (more columns than the file has rows) is
// reported by its length alone: it is wrong, whatever it holds, and its
// repeats are not expanded ("p*2147483648" once took 8 GB).
std::vector<float> parse_row(const std::string& line, size_t pos, const std::string& where,
                             size_t max_items, bool* too_long) {
  std::vector<float> row;
  *too_long = false;
  while (auto tok = parse_string(line, pos)) {
    size_t star = tok->find('*');
    auto x = parse_double(tok->substr(0, star));
    long count = 1;
    if (star != std::string::npos) {
      auto c = parse_long(tok->substr(star + 1));
      if (!c || *c < 0) raise(8150, "ReadMatBigram: Int expected after * (" + *tok + ") at " + where);
      count = *c;
    }
    if (!x) raise(8150, "ReadMatBigram: Float expected (" + *tok + ") at " + where);
    if (static_cast<size_t>(count) > max_items - row.size()) {
      *too_long = true;
      return row;
    }
    row.insert(row.end(), count, static_cast<float>(*x));
  }
  return row;
}

}  // namespace

MatrixBigram parse_matrix_bigram(const std::string& text, const std::string& origin, Reporter& r) {
  MatrixBigram bg;
  size_t b = 0;
  int line_no = 0;
  const size_t max_items = static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  while (b < text.size()) {
    size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    const std::string line = text.substr(b, e - b);
    b = e + 1;
    ++line_no;
    size_t pos = 0;
    auto word = parse_string(line, pos);
    if (!word) continue;
    if (line == "\\data\\") raise(3030, "HBuild: File specified is not a matrix bigram: " + origin);
    const std::string where = strf("line %d of %s", line_no, origin.c_str());
    bool too_long = false;
    std::vector<float> row = parse_row(line, pos, where, max_items, &too_long);
    const int p = static_cast<int>(bg.words.size()) + 1;
    if (too_long) {
      if (bg.words.empty()) raise(8150, "ReadMatBigram: More columns than rows in bigram " + origin);
      raise(8150, strf("ReadMatBigram: Wrong number of items in row %d at %s", p, where.c_str()));
    }
    if (bg.words.empty()) {
      if (row.empty()) raise(8151, "ReadMatBigram: First row invalid (0 entries) at " + where);
    } else {
      if (bg.words.size() == bg.logprob[0].size())
        raise(8150, "ReadMatBigram: More rows than columns in bigram at " + where);
      for (const auto& w : bg.words)
        if (w == *word) raise(8150, "ReadMatBigram: Duplicated name " + w + " in bigram at " + where);
      if (row.size() != bg.logprob[0].size())
        raise(8150, strf("ReadMatBigram: Wrong number of items in row %d at %s", p, where.c_str()));
    }
    float sum = 0;
    for (size_t j = 0; j < row.size(); ++j) {
      if (row[j] < 0)
        raise(8151, strf("ReadMatBigram: In bigram, entry %d for %s is -ve (%e) at %s", static_cast<int>(j + 1),
                         word->c_str(), row[j], where.c_str()));
      sum += row[j];
      // HTK's log of anything below its smallest log argument is LZERO.
      row[j] = row[j] < MINLARG ? LZEROF : static_cast<float>(std::log(row[j]));
    }
    if (sum < 0.99 || sum > 1.01)
      r.warning(8151, strf("ReadMatBigram: Row %d of bigram %s adds up to %f", p, origin.c_str(), sum));
    bg.words.push_back(*word);
    bg.logprob.push_back(std::move(row));
  }
  if (bg.words.empty()) raise(8151, "ReadMatBigram: First row invalid (0 entries) in " + origin);
  if (bg.words.size() < bg.logprob[0].size())
    raise(8150, "ReadMatBigram: More columns than rows in bigram " + origin);
  return bg;
}

Lattice build_matrix_bigram(const MatrixBigram& bg, const Dictionary& dict, const std::string& enter,
                            const std::string& exit, const std::optional<std::string>& zap_unknown) {
  const int n = static_cast<int>(bg.words.size());
  if (bg.words.front() != enter) raise(3030, "ProcessMatBiGram: Bigram does not contain ENTER symbol " + enter);
  if (bg.words.back() != exit) raise(3030, "ProcessMatBiGram: Bigram does not contain EXIT symbol " + exit);
  Lattice lat;
  lat.has_lm = true;
  std::vector<int> node(n, -1);
  for (int i = 0; i < n; ++i) {
    if (zap_unknown && bg.words[i] == *zap_unknown) continue;
    if (bg.words[i] != "!NULL" && !dict.find(bg.words[i]))
      raise(3031, "ProcessMatBiGram: Word " + bg.words[i] + " in LM not in WordList");
    node[i] = static_cast<int>(lat.nodes.size());
    lat.nodes.emplace_back();
    lat.nodes.back().word = bg.words[i];
  }
  for (int i = 0; i + 1 < n; ++i) {
    if (node[i] < 0) continue;
    for (int j = 1; j < (i == 0 ? n - 1 : n); ++j) {
      if (node[j] < 0) continue;
      SlfLink k;
      k.start = node[i];
      k.end = node[j];
      k.lm = bg.logprob[i][j];
      lat.links.push_back(k);
    }
  }
  return lat;
}

}  // namespace ghtk
