// HDMan's phone accounting: the phones written (in order of first use, for
// -n) and, for the log, how often each base phone (the triphone's centre)
// was used, split into the phones predefined by -p and the new ones.
// HTK keeps both in one flag per name, so a name listed or counted once is
// not listed again (a monophone first seen as a triphone centre never
// reaches the -n list); this reproduces that.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

namespace ghtk {

class PhoneTally {
 public:
  explicit PhoneTally(bool list_phones) : list_(list_phones) {}
  // -p: a predefined phone (HtkError 1430 past HDMan's 500).
  void define(const std::string& phone);
  // A phone written to the dictionary (HtkError 1430 past 500 new phones).
  void put(const std::string& phone);
  // The -n file: each phone on its own line, HTK-escaped.
  const std::string& phone_list() const { return list_text_; }
  // The log's "Def/New Phone Usage Counts" sections.
  std::string usage_counts() const;

 private:
  int count(const std::string& name) const;
  bool list_;
  std::unordered_map<std::string, int> aux_;  // HTK's LabId aux
  std::vector<std::string> defined_, fresh_;
  std::string list_text_;
};

}  // namespace ghtk
