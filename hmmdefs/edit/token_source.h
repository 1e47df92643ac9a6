// HTK's ReadString over a text file HHEd reads (stats files, trees files):
// white-space separated, possibly quoted, strings; and the rest of a line.
#pragma once
#include <cctype>
#include <optional>
#include <string>

#include "htkio/base/strings.h"

namespace ghtk {

struct TokenSource {
  const std::string& text;
  size_t pos = 0;
  bool next(std::string& out) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    if (pos >= text.size()) return false;
    std::optional<std::string> s = parse_string(text, pos);
    if (!s) return false;
    out = *s;
    return true;
  }
  std::string line() {
    const size_t e = text.find('\n', pos);
    std::string l = text.substr(pos, e == std::string::npos ? std::string::npos : e - pos);
    pos = e == std::string::npos ? text.size() : e + 1;
    return l;
  }
};

}  // namespace ghtk
