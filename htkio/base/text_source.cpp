#include "htkio/base/text_source.h"

#include <cctype>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

int TextSource::get() {
  pushed_ = false;
  return pos_ < t_.size() ? static_cast<unsigned char>(t_[pos_++]) : kEof;
}

void TextSource::unget(int c) {
  if (c != kEof) --pos_;
  pushed_ = c != kEof;
}

bool TextSource::space(int c) { return c != kEof && std::isspace(c); }

void TextSource::skip_comment() {
  int c = get();
  while (c != kEof && (space(c) || c == '#')) {
    if (c == '#')
      while (c != kEof && c != '\n') c = get();
    c = get();
  }
  unget(c);
}

void TextSource::skip_white() {
  int c = get();
  unget(c);
  if (!space(c)) return;  // leaves was_newline as it was
  was_newline = false;
  do {
    c = get();
    if (c == '\n') was_newline = true;
  } while (space(c));
  if (c == kEof) was_newline = true;
  unget(c);
}

bool TextSource::skip_line() {
  int c = get();
  while (c != kEof && c != '\n') c = get();
  return c != kEof;
}

std::optional<std::string> TextSource::read_string() {
  int c;
  while (space(c = get())) {
  }
  if (c == kEof) return std::nullopt;
  int q = 0;
  if (c == '"' || c == '\'') {
    q = c;
    c = get();
  }
  std::string s;
  while (true) {
    if (q) {
      if (c == kEof) raise(5013, "ReadString: File end within quoted string at " + position());
      if (c == q) return s;
    } else if (c == kEof || space(c)) {
      unget(c);
      return s;
    }
    if (c == '\\') {
      c = get();
      if (c == kEof) return std::nullopt;
      if (c >= '0' && c <= '7') {
        int n = c - '0';
        c = get();
        if (c < '0' || c > '7') return std::nullopt;
        n = n * 8 + c - '0';
        c = get();
        if (c < '0' || c > '7') return std::nullopt;
        c += n * 8 - '0';
      }
    }
    s += static_cast<char>(c);
    if (s.size() >= 256) raise(5013, "ReadString: String too long at " + position());
    c = get();
  }
}

std::optional<std::string> TextSource::read_raw_string() {
  int c;
  while (space(c = get())) {
  }
  if (c == kEof) return std::nullopt;
  std::string s;
  while (c != kEof && !space(c)) {
    s += static_cast<char>(c);
    if (s.size() >= 256) raise(5013, "ReadRawString: String too long");
    c = get();
  }
  unget(c);
  return s;
}

// The file offset counts a pushed-back character as read; the column
// counts the characters of the line up to and including that offset.
std::string TextSource::position() const {
  size_t p = pos_ + (pushed_ ? 1 : 0);
  int line = 1, col = 0;
  for (size_t i = 0; i <= p; ++i) {
    if (i < t_.size() && t_[i] == '\n') {
      ++line;
      col = 0;
    } else {
      ++col;
    }
  }
  return strf("line %d/col %d/char %zu in %s", line, col, p, origin_.c_str());
}

}  // namespace ghtk
