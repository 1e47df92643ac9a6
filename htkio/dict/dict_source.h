// A source dictionary as HDMan reads it: sorted, one pronunciation a line,
// read a word (all its consecutive lines) at a time, so dictionaries of any
// size stream through. Comment lines start with one of the comment
// characters; HTK string quoting, or raw words (IR); UW/LW of the source's
// script change the words as they are read.
#pragma once
#include <optional>
#include <string>

#include "htkio/base/text_source.h"
#include "htkio/dict/dict_script.h"
#include "htkio/dict/dict_word.h"

namespace ghtk {

struct DictSourceOptions {
  std::string comment_chars = "#";  // -a
  std::string boundary = "#";       // -b
  int head_skip = 0;                // -h: header lines to skip
  bool raw = false;                 // IR in the source's script
  std::optional<DictOp> input_case; // UW/LW in the source's script
};

class DictSource {
 public:
  // path names the dictionary (errors, its source tag: the file name).
  // HtkError 1413 when it has no first word.
  DictSource(std::string text, std::string path, const DictSourceOptions& opt);
  DictSource(const DictSource&) = delete;
  DictSource& operator=(const DictSource&) = delete;

  // The next word not yet loaded, nullptr once the dictionary is done.
  const std::string* next_word() const { return next_ ? &next_->word : nullptr; }
  // HDMan's ScanDict: loads words up to reqd; true when reqd was found
  // (then it is in word()). HtkError 1452 for a word out of order.
  bool scan_to(const std::string& reqd);
  // The word loaded last (edited in place by the scripts).
  DictWord& word() { return word_; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  int total_words() const { return total_words_; }
  int total_prons() const { return total_prons_; }

 private:
  struct Entry {
    std::string word, outsym;
    bool has_outsym = false;  // "[]" is an empty output symbol
    DictPron pron;
  };
  std::optional<Entry> read_entry();
  std::optional<Entry> read_fields();
  void load_word();

  std::string text_, path_, source_;
  DictSourceOptions opt_;
  TextSource src_;
  std::optional<Entry> next_;
  DictWord word_;
  bool have_word_ = false;
  int total_words_ = 0, total_prons_ = 0;
};

}  // namespace ghtk
