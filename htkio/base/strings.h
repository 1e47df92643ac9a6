// String helpers and HTK's string quoting rules (ParseString/ReWriteString
// of the HTK Book: quotes ' or ", backslash escapes, \ooo octal escapes).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ghtk {

// printf into a std::string.
std::string strf(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

std::string to_upper(std::string s);
std::string_view trim(std::string_view s);
// Splits on runs of white space.
std::vector<std::string> split_ws(std::string_view s);
bool starts_with(std::string_view s, std::string_view prefix);
bool ends_with(std::string_view s, std::string_view suffix);

// Strict numeric parsing: the whole (trimmed) text must be a number.
std::optional<long> parse_long(std::string_view s);
std::optional<double> parse_double(std::string_view s);

// Reads one HTK string starting at pos (leading white space skipped):
// quoted with ' or " (to the matching quote) or unquoted (to white space),
// with \c and \ooo escapes resolved. Returns nullopt at end of text; sets
// pos past the string; sets *was_quoted if given. Throws HtkError 5013 on
// an unterminated quote.
std::optional<std::string> parse_string(std::string_view text, size_t& pos,
                                        bool* was_quoted = nullptr);

// Writes s so parse_string reads it back: quoted with " (or ' when s starts
// with ") only when s starts with a quote, escapes backslashes and the quote
// character, writes non-printing bytes as \ooo. quote = 0 picks HTK's rule;
// '"' or '\'' forces that quote; '\\' writes no quotes and escapes a quote
// that starts s (HTK's ReWriteString with ESCAPE_CHAR).
std::string rewrite_string(std::string_view s, char quote = 0);

// File name helpers in HTK's sense.
std::string base_name(std::string_view path);        // "a/b/c.lab" -> "c.lab"
std::string strip_extension(std::string_view name);  // "c.lab" -> "c"
std::string extension_of(std::string_view name);     // "c.lab" -> "lab"
std::string dir_of(std::string_view path);           // "a/b/c" -> "a/b/"  ("" if none)
// Joins a directory and a file name with '/' unless dir is empty.
std::string join_path(std::string_view dir, std::string_view name);

}  // namespace ghtk
