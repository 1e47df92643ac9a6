#include "lattice/wordnet/word_pair_grammar.h"

#include <cctype>
#include <cmath>
#include <unordered_map>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {
const char* kSentenceEnd = "SENTENCE-END";
}

WordPairGrammar parse_word_pair(const std::string& text, const std::string& origin, const Dictionary& words) {
  size_t pos = 0;
  int line_no = 1;
  auto skip_space = [&] {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos])))
      if (text[pos++] == '\n') ++line_no;
  };
  auto fail = [&](const std::string& what) {
    raise(3040, strf("ReadWPGrammar: %s at line %d of %s", what.c_str(), line_no, origin.c_str()));
  };
  skip_space();
  if (pos < text.size() && text[pos] == '/') {
    if (text.compare(pos, 2, "/*") != 0) fail("/ illegal outside a /* */ comment");
    size_t end = text.find("*/", pos + 2);
    if (end == std::string::npos) fail("unterminated /* comment");
    for (; pos < end + 2; ++pos)
      if (text[pos] == '\n') ++line_no;
    skip_space();
  }
  if (pos >= text.size()) raise(3040, "ReadWPGrammar: Unexpected eof while reading " + origin);
  WordPairGrammar g;
  std::unordered_map<std::string, bool> seen;
  while (pos < text.size()) {
    size_t e = text.find('\n', pos);
    if (e == std::string::npos) e = text.size();
    const std::string line = text.substr(pos, e - pos);
    const bool entry = !line.empty() && line[0] == '>';
    std::vector<std::string> tok = split_ws(entry ? line.substr(1) : line);
    if (!tok.empty()) {
      if (tok.size() > 1) fail("one word per line expected (" + line + ")");
      if (entry) {
        if (!seen.emplace(tok[0], true).second) fail("second entry for " + tok[0]);
      } else {
        if (g.entries.empty()) fail("> expected");
        // HTK drops a follower line's first character, so it must be indented.
        if (!std::isspace(static_cast<unsigned char>(line[0]))) fail("follower " + tok[0] + " not indented");
      }
      if (tok[0] != kSentenceEnd && !words.find(tok[0]))
        fail("Word " + tok[0] + " not in wordlist but in grammar file");
      if (entry) g.entries.push_back({tok[0], {}});
      else g.entries.back().followers.push_back(tok[0]);
    } else if (entry) {
      fail("Word entry expected");
    }
    pos = e + 1;
    ++line_no;
  }
  return g;
}

Lattice build_word_pair(const WordPairGrammar& g,
                        const std::optional<std::pair<std::string, std::string>>& bracket) {
  // HTK numbers the entries from the last one in the file, SENTENCE-END as 0.
  std::unordered_map<std::string, int> node;
  int n = 0;
  for (auto it = g.entries.rbegin(); it != g.entries.rend(); ++it)
    node[it->word] = it->word == kSentenceEnd ? 0 : ++n;
  if (!node.count(kSentenceEnd)) raise(3040, "ReadWPGrammar: no >SENTENCE-END entry (sentence starts)");
  const int end = n + 1;
  Lattice lat;
  lat.has_lm = true;
  lat.nodes.resize(n + 2);
  for (auto it = g.entries.rbegin(); it != g.entries.rend(); ++it) {
    const int from = node[it->word];
    if (from > 0) lat.nodes[from].word = it->word;
    const double l = std::log(1.0 / static_cast<float>(it->followers.size()));
    for (auto f = it->followers.rbegin(); f != it->followers.rend(); ++f) {
      auto to = node.find(*f);
      if (to == node.end()) raise(3040, "ReadWPGrammar: follower " + *f + " of " + it->word + " has no entry");
      SlfLink k;
      k.start = from;
      k.end = to->second == 0 ? end : to->second;
      k.lm = l;
      lat.links.push_back(k);
    }
  }
  if (bracket) {
    lat.nodes[0].word = bracket->first;
    lat.nodes[end].word = bracket->second;
  }
  return lat;
}

}  // namespace ghtk
