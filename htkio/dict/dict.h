// HTK pronunciation dictionaries: one pronunciation a line,
//   WORD [[OUTSYM]] [PRONPROB] unit ...
// words and units in HTK quoting; a word may have several lines.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace ghtk {

struct Pronunciation {
  std::string word;
  std::string outsym;       // [OUTSYM]; "" with has_outsym means "[]" (no output)
  bool has_outsym = false;  // false: the word itself is output
  double prob = 1.0;        // PRONPROB, in (0,1]
  std::vector<std::string> units;
  // What a recogniser prints for this pronunciation ("" for "[]").
  const std::string& output() const { return has_outsym ? outsym : word; }
  // The log probability as HTK keeps it (HDict NewPron): a float log,
  // LZERO below 1e-6, 0 for values out of range.
  float log_prob() const;
};

class Dictionary {
 public:
  // Reads an HTK dictionary. Throws HtkError 8050/8013 naming file and line.
  static Dictionary load(const std::string& path);
  static Dictionary parse(const std::string& text, const std::string& origin);

  // The pronunciations of word in file order, nullptr if absent.
  const std::vector<Pronunciation>* find(const std::string& word) const;
  // All words in first-appearance order.
  std::vector<std::string> words() const;
  // All distinct units used, sorted.
  std::vector<std::string> units() const;
  size_t num_words() const { return order_.size(); }
  size_t num_prons() const { return nprons_; }

  void add(Pronunciation p);
  // HTK's WriteDict layout (words sorted, 16-column fields).
  std::string format() const;

 private:
  std::map<std::string, std::vector<Pronunciation>> prons_;
  std::vector<std::string> order_;
  size_t nprons_ = 0;
};

}  // namespace ghtk
