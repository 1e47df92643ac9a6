// HTK's Source (HShell): a text read character by character with one
// pushback, and the "newline seen" flag that skipping white space leaves
// for the reader of an argument list. Scripts and dictionaries that HTK
// reads this way (HLEd and HDMan edit scripts, HDMan's source
// dictionaries) are read with it, so odd layouts read as HTK reads them.
#pragma once
#include <optional>
#include <string>

namespace ghtk {

class TextSource {
 public:
  static constexpr int kEof = -1;
  // text and origin must outlive the source.
  TextSource(const std::string& text, const std::string& origin) : t_(text), origin_(origin) {}

  int get();
  void unget(int c);
  static bool space(int c);
  // SkipComment: white space and '#' comment lines.
  void skip_comment();
  // SkipWhiteSpace: sets was_newline when a newline (or the end) is
  // crossed; leaves it as it was when no white space follows.
  void skip_white();
  // SkipLine: past the next newline; false at the end of the text.
  bool skip_line();
  // ReadString: quoted or plain, \c and \ooo escapes; nullopt at the end
  // (or on a broken escape, as HTK's FALSE). HtkError 5013 on an
  // unterminated quote or a string of 256 characters.
  std::optional<std::string> read_string();
  // ReadRawString: the next white-space delimited word, no escapes.
  std::optional<std::string> read_raw_string();
  // HTK's SrcPosition: "line L/col C/char N in origin".
  std::string position() const;
  const std::string& origin() const { return origin_; }

  // HTK's Source leaves wasNewline uninitialised until white space is
  // skipped; HTK's tools as run find it set.
  bool was_newline = true;

 private:
  const std::string& t_;
  const std::string& origin_;
  size_t pos_ = 0;
  bool pushed_ = false;
};

}  // namespace ghtk
