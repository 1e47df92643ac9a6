// HMM lists: one "logical [physical]" per line, HTK string quoting.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

struct HmmListEntry {
  std::string logical;
  std::string physical;  // == logical when the line has one name
};

// Parses list text; origin names it in errors (HtkError 7060 for a line with
// more than two names).
std::vector<HmmListEntry> parse_hmm_list(const std::string& text, const std::string& origin);
// Reads a list file (HtkError 7010 if it cannot be opened).
std::vector<HmmListEntry> read_hmm_list(const std::string& path);

// The list HTK's SaveHMMList writes for a set: logical names in table
// order, each followed by its physical name when different.
std::string format_hmm_list(const HmmSet& hs);
void save_hmm_list(const HmmSet& hs, const std::string& path);

}  // namespace ghtk
