// HParse's driver: compile a grammar file into an SLF word network (and,
// in V1 compatibility mode, a dictionary).
#pragma once
#include <string>

#include "htkio/base/report.h"
#include "lattice/wordnet/grammar.h"

namespace ghtk {

struct HParseJob {
  GrammarOptions grammar;
  std::string grammar_file, lattice_file;
  std::string dict_file;  // -d ("" = none)
  bool lm = false;        // -l: LM log probabilities in the lattice
  bool binary = false;    // -b
};

// Syntax errors also print the grammar line with a caret on stderr.
void run_hparse(const HParseJob& job, Reporter& rep);

}  // namespace ghtk
