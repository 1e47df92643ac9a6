// HDMan's edit commands applied to one word buffer, each as HTK 3.4.1's
// HDMan applies it (boundary symbols included where HDMan includes them).
#pragma once
#include <functional>
#include <string>

#include "htkio/base/report.h"
#include "htkio/dict/dict_script.h"
#include "htkio/dict/dict_word.h"

namespace ghtk {

// HDMan's trace flags (-T, octal).
enum DictTrace : int {
  kDictTop = 01, kDictWordBuf = 02, kDictValid = 04, kDictEdit = 010, kDictEditDetail = 020,
  kDictScripts = 040, kDictNewPhones = 0100, kDictSourceDel = 0200, kDictWordDel = 0400
};

struct DictEditEnv {
  std::string boundary = "#";  // -b: the word boundary symbol
  bool is_input = false;       // a source script (UW/LW were applied on reading)
  std::string dict_name;       // for the traces
  // The word's entries as the traces print them, indented by margin.
  std::function<std::string(const DictWord&, int margin)> format;
};

// Applies every command of s to w, stopping once w has no pronunciation
// left. Returns the number of pronunciations DS removed (HDMan takes them
// off the dictionary's count of pronunciations used). HtkError 1430/1450
// as HDMan (null phone for a context command, unknown stress system).
int edit_dict_word(DictWord& w, const DictScript& s, const DictEditEnv& env, Reporter& rep);

}  // namespace ghtk
