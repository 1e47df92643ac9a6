#include "grasp/results_text.h"

#include <regex>
#include <sstream>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk::grasp {

WordResults parse_word_results(const std::string& text, const std::string& origin) {
  static const std::regex word(
      R"(WORD: %Corr=([-0-9.]+), Acc=([-0-9.]+) \[H=(\d+), D=(\d+), S=(\d+), I=(\d+), N=(\d+)\])");
  std::smatch m;
  if (!std::regex_search(text, m, word))
    raise(5010, "ParseWordResults: no HResults WORD line in " + origin);
  WordResults w;
  w.correct = std::stod(m[1]);
  w.accuracy = std::stod(m[2]);
  w.hits = std::stoi(m[3]);
  w.deletions = std::stoi(m[4]);
  w.substitutions = std::stoi(m[5]);
  w.insertions = std::stoi(m[6]);
  w.total = std::stoi(m[7]);
  return w;
}

namespace {
[[noreturn]] void bad(const std::string& origin, const std::string& why) {
  raise(5010, "ParseConfusion: " + why + " in the confusion matrix of " + origin);
}
std::vector<int> ints(const std::vector<std::string>& words, size_t from, size_t n,
                      const std::string& origin) {
  std::vector<int> v;
  for (size_t i = from; i < from + n; ++i) {
    auto x = i < words.size() ? parse_long(words[i]) : std::nullopt;
    if (!x) bad(origin, "a count is missing or not a number");
    v.push_back(static_cast<int>(*x));
  }
  return v;
}
}  // namespace

Confusion parse_confusion(const std::string& text, const std::string& origin) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  size_t i = 0;
  while (i < lines.size() && lines[i].find("Confusion Matrix") == std::string::npos) ++i;
  if (i == lines.size()) raise(5010, "ParseConfusion: no confusion matrix in " + origin);
  // Column labels are written downwards, one character every 4 columns
  // from column 7; the last header line also holds "Del".
  std::vector<std::string> header;
  for (++i; i < lines.size(); ++i) {
    header.push_back(lines[i]);
    if (lines[i].find("Del") != std::string::npos) break;
  }
  if (i == lines.size()) bad(origin, "no header");
  size_t del_at = header.back().find("Del");
  size_t ncols = del_at > 7 ? (del_at - 7 + 3) / 4 : 0;
  Confusion c;
  for (size_t k = 0; k < ncols; ++k) {
    std::string name;
    for (const std::string& h : header) {
      size_t at = 7 + 4 * k;
      if (at < h.size() && h[at] != ' ') name += h[at];
    }
    if (name.empty()) bad(origin, "an empty column label");
    c.columns.push_back(name);
  }
  for (++i; i < lines.size(); ++i) {
    auto w = split_ws(lines[i]);
    if (w.empty() || starts_with(lines[i], "====")) break;
    if (w[0] == "Ins") {
      c.insertions = ints(w, 1, ncols, origin);
      break;
    }
    c.rows.push_back(w[0]);
    c.counts.push_back(ints(w, 1, ncols, origin));
    c.deletions.push_back(ints(w, 1 + ncols, 1, origin)[0]);
  }
  if (c.rows.empty() || c.insertions.size() != ncols) bad(origin, "missing rows or Ins line");
  return c;
}

}  // namespace ghtk::grasp
