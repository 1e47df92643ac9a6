// HBuild -w: a word-pair grammar (the ARPA Resource Management format) as a
// word network laid out as HTK 3.4.1's HBuild does.
//
// File: a "/* ... */" comment header, then entries: a line ">WORD" followed
// by one indented line per word that may follow it. The entry
// SENTENCE-END lists the words that may start a sentence; SENTENCE-END as a
// follower ends it. Network: node 0 start, entries in reverse file order,
// last node end; each entry's links share l = ln(1/#followers).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

struct WordPairGrammar {
  struct Entry {
    std::string word;
    std::vector<std::string> followers;  // file order
  };
  std::vector<Entry> entries;  // file order
};

// HtkError 3040 naming file and line on bad input or a word not in words.
WordPairGrammar parse_word_pair(const std::string& text, const std::string& origin, const Dictionary& words);

// bracket: -t start and end words for the first and last node (else !NULL).
// Every follower must have an entry and SENTENCE-END must have one (HTK
// builds a broken network otherwise); HtkError 3040.
Lattice build_word_pair(const WordPairGrammar& g,
                        const std::optional<std::pair<std::string, std::string>>& bracket = {});

}  // namespace ghtk
