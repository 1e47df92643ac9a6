// GNet's driver (our tool): read a word network (SLF, or an HParse grammar
// compiled on the fly), then draw it as Graphviz DOT or check it against a
// dictionary and an HMM list.
#pragma once
#include <string>

#include "htkio/base/report.h"

namespace ghtk {

struct GNetJob {
  std::string command;     // dot | check
  std::string network;
  std::string dict_file;   // -d (check)
  std::string hmm_list;    // -h (check, "" = none)
};

// The exit status: 1 when check finds a problem, else 0.
int run_gnet(const GNetJob& job, Reporter& rep);

}  // namespace ghtk
