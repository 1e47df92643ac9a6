#include "htkio/base/strings.h"

#include <cctype>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "htkio/base/error.h"

namespace ghtk {

std::string strf(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  va_list ap2;
  va_copy(ap2, ap);
  int n = std::vsnprintf(nullptr, 0, fmt, ap);
  va_end(ap);
  std::string out(n > 0 ? n : 0, '\0');
  if (n > 0) std::vsnprintf(out.data(), n + 1, fmt, ap2);
  va_end(ap2);
  return out;
}

std::string to_upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string_view trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> split_ws(std::string_view s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.emplace_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
bool ends_with(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

std::optional<long> parse_long(std::string_view s) {
  std::string t(trim(s));
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(t.c_str(), &end, 10);
  if (errno || *end) return std::nullopt;
  return v;
}

std::optional<double> parse_double(std::string_view s) {
  std::string t(trim(s));
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (*end) return std::nullopt;
  return v;
}

static bool is_octal(char c) { return c >= '0' && c <= '7'; }

std::optional<std::string> parse_string(std::string_view text, size_t& pos, bool* was_quoted) {
  while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
  if (pos >= text.size()) return std::nullopt;
  char q = 0;
  if (text[pos] == '"' || text[pos] == '\'') q = text[pos++];
  if (was_quoted) *was_quoted = q != 0;
  std::string out;
  while (true) {
    if (pos >= text.size()) {
      if (q) raise(5013, "ReadString: File end within quoted string");
      return out;
    }
    char c = text[pos];
    if (q ? c == q : std::isspace(static_cast<unsigned char>(c))) {
      if (q) ++pos;
      return out;
    }
    if (c == '\\' && pos + 1 < text.size()) {
      ++pos;
      if (pos + 2 < text.size() && is_octal(text[pos]) && is_octal(text[pos + 1]) &&
          is_octal(text[pos + 2])) {
        c = static_cast<char>(64 * (text[pos] - '0') + 8 * (text[pos + 1] - '0') +
                              (text[pos + 2] - '0'));
        pos += 2;
      } else {
        c = text[pos];
      }
    }
    out += c;
    ++pos;
  }
}

std::string rewrite_string(std::string_view s, char quote) {
  const bool escape_only = quote == '\\';
  char q = escape_only ? 0 : quote;
  if (!escape_only && q != '"' && q != '\'') {
    q = 0;
    if (!s.empty() && s[0] == '"') q = '\'';
    else if (!s.empty() && s[0] == '\'') q = '"';
  }
  std::string out;
  if (q) out += q;
  for (unsigned char c : s) {
    const bool lead_quote = escape_only && out.empty() && (c == '"' || c == '\'');
    if (c == '\\' || (q && c == q) || lead_quote) {
      out += '\\';
      out += static_cast<char>(c);
    } else if (std::isprint(c)) {
      out += static_cast<char>(c);
    } else {
      out += '\\';
      out += static_cast<char>('0' + (c / 64) % 8);
      out += static_cast<char>('0' + (c / 8) % 8);
      out += static_cast<char>('0' + c % 8);
    }
  }
  if (q) out += q;
  return out;
}

std::string base_name(std::string_view path) {
  size_t p = path.find_last_of('/');
  return std::string(p == std::string_view::npos ? path : path.substr(p + 1));
}

std::string strip_extension(std::string_view name) {
  size_t slash = name.find_last_of('/');
  size_t dot = name.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash))
    return std::string(name);
  return std::string(name.substr(0, dot));
}

std::string extension_of(std::string_view name) {
  size_t slash = name.find_last_of('/');
  size_t dot = name.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash))
    return "";
  return std::string(name.substr(dot + 1));
}

std::string dir_of(std::string_view path) {
  size_t p = path.find_last_of('/');
  return p == std::string_view::npos ? std::string() : std::string(path.substr(0, p + 1));
}

std::string join_path(std::string_view dir, std::string_view name) {
  if (dir.empty()) return std::string(name);
  std::string out(dir);
  if (out.back() != '/') out += '/';
  out += name;
  return out;
}

}  // namespace ghtk
