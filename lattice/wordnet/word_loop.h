// HBuild: word-loop networks from a word list (HTK 3.4.1's layout: entry
// !NULL, loop-start !NULL, one node per word with l = log(1/#words),
// loop-end !NULL, exit !NULL; -t puts bracket words on entry and exit).
#pragma once
#include <optional>
#include <string>
#include <utility>

#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

// Words in word-list order (HTK uses its hash-table order, which depends on
// memory addresses and changes from run to run; the language is the same).
// bracket: -t start and end words for the first and last node.
Lattice build_word_loop(const Dictionary& words,
                        const std::optional<std::pair<std::string, std::string>>& bracket = {});

}  // namespace ghtk
