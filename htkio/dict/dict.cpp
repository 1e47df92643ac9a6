#include "htkio/dict/dict.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/log_math.h"
#include "htkio/base/strings.h"
#include "htkio/slf/slf.h"

namespace ghtk {

float Pronunciation::log_prob() const {
  const float p = static_cast<float>(prob);
  if (p >= 1e-6f && p <= 1.0f) return static_cast<float>(std::log(static_cast<double>(p)));
  return p >= 0.0f && p < 1e-6f ? LZEROF : 0.0f;
}

namespace {

// The words of one line, HTK-quoted; line numbers for messages.
std::vector<std::string> line_tokens(std::string_view line, const std::string& where) {
  std::vector<std::string> out;
  size_t pos = 0;
  try {
    while (auto s = parse_string(line, pos)) {
      // An empty quoted string still counts as a token ("" as a unit).
      out.push_back(*s);
    }
  } catch (const HtkError& e) {
    raise(8050, std::string("ReadDict: bad quoting (") + e.what() + ") " + where);
  }
  return out;
}

}  // namespace

Dictionary Dictionary::load(const std::string& path) {
  return parse(read_source_file(path, 8010, "ReadDict: Can't open file"), path);
}

Dictionary Dictionary::parse(const std::string& text, const std::string& origin) {
  Dictionary d;
  size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++line_no;
    std::string where = strf("in %s, line %d", origin.c_str(), line_no);
    auto tok = line_tokens(line, where);
    if (tok.empty()) continue;
    Pronunciation p;
    p.word = tok[0];
    bool have_prob = false;
    for (size_t i = 1; i < tok.size(); ++i) {
      const std::string& t = tok[i];
      if (t.size() >= 2 && t.front() == '[' && t.back() == ']') {
        if (p.has_outsym || !p.units.empty())
          raise(8050, strf("ReadDict: Only single outsym allowed for word %s %s", p.word.c_str(),
                           where.c_str()));
        p.outsym = t.substr(1, t.size() - 2);
        p.has_outsym = p.outsym != p.word;
        continue;
      }
      // A number before the first unit is the pronunciation probability.
      if (p.units.empty() && !have_prob) {
        char* endp = nullptr;
        double v = std::strtod(t.c_str(), &endp);
        if (endp != t.c_str()) {
          if (v <= 0.0 || v > 1.0 || *endp != 0)
            raise(8050, strf("ReadDict: Probability malformed %s %s", t.c_str(), where.c_str()));
          p.prob = v;
          have_prob = true;
          continue;
        }
      }
      p.units.push_back(t);
    }
    d.add(std::move(p));
  }
  return d;
}

void Dictionary::add(Pronunciation p) {
  auto& v = prons_[p.word];
  if (v.empty()) order_.push_back(p.word);
  v.push_back(std::move(p));
  ++nprons_;
}

const std::vector<Pronunciation>* Dictionary::find(const std::string& word) const {
  auto it = prons_.find(word);
  return it == prons_.end() ? nullptr : &it->second;
}

std::vector<std::string> Dictionary::words() const { return order_; }

std::vector<std::string> Dictionary::units() const {
  std::set<std::string> u;
  for (const auto& [w, ps] : prons_)
    for (const auto& p : ps) u.insert(p.units.begin(), p.units.end());
  return {u.begin(), u.end()};
}

std::string Dictionary::format() const {
  const int width = 16;
  bool with_out = false, with_probs = false;
  for (const auto& [w, ps] : prons_)
    for (const auto& p : ps) {
      if (p.has_outsym) with_out = true;
      if (p.prob != 1.0) with_probs = true;
    }
  auto pad = [](std::string& s, int n, int min) { s.append(std::max(n, min), ' '); };
  std::string out;
  // std::map iterates in strcmp order, as HTK sorts its word list.
  for (const auto& [w, ps] : prons_) {
    for (const auto& p : ps) {
      std::string word = slf_escape(w);
      out += word;
      pad(out, width - static_cast<int>(word.size()), 1);
      if (p.has_outsym && p.outsym.empty()) {
        out += "[]";
        pad(out, width - 2, 0);
      } else if (p.has_outsym) {
        std::string o = slf_escape(p.outsym);
        out += "[" + o + "]";
        pad(out, width - static_cast<int>(o.size()) - 2, 0);
      } else if (with_out) {
        pad(out, width, 0);
      }
      if (with_probs) {
        if (p.prob < 1.0) out += strf(" %8.6f", p.prob);
        else pad(out, 9, 0);
      }
      for (const auto& u : p.units) out += " " + slf_escape(u);
      out += "\n";
    }
  }
  return out;
}

}  // namespace ghtk
