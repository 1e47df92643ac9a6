// One word of HDMan's word buffer: the word, its output symbol and its
// pronunciations, each held as HDMan holds it: the phones between two
// word-boundary symbols (phones[0] and phones.back()), which edits may
// move, replace or delete like any phone.
#pragma once
#include <string>
#include <vector>

namespace ghtk {

struct DictPron {
  std::vector<std::string> phones;  // boundary, phones..., boundary
  float prob = 1.0f;
  std::string source;               // the source dictionary's file name (no directory)
};

struct DictWord {
  std::string word;
  std::string outsym;  // the word itself when the entry has none
  std::vector<DictPron> prons;
};

}  // namespace ghtk
