// HSGen's driver: read the word network and the dictionary, print random
// sentences (and statistics) as HTK's HSGen.
#pragma once
#include <string>

#include "htkio/base/report.h"
#include "lattice/wordnet/sentence_gen.h"

namespace ghtk {

struct HSGenJob {
  SentenceGenOptions gen;
  std::string lattice_file, dict_file;
};

void run_hsgen(const HSGenJob& job, Reporter& rep);

}  // namespace ghtk
