// HBuild's driver: read the word list and the grammar source, build the
// word network (a word loop, a back-off bigram -n, a matrix bigram -m, a
// word-pair grammar -w, or a flattened multi-level lattice -x) and write it
// as SLF, with HTK's trace lines.
#pragma once
#include <optional>
#include <string>
#include <utility>

#include "htkio/base/report.h"

namespace ghtk {

struct HBuildJob {
  enum class Source { WordLoop, BackoffBigram, MatrixBigram, WordPair, Lattice };
  Source source = Source::WordLoop;
  std::string source_file;  // -n, -m, -w or -x file
  std::string word_list, lattice_file;
  std::optional<std::pair<std::string, std::string>> start_end;  // -s s1 s2
  std::optional<std::pair<std::string, std::string>> bracket;    // -t s1 s2
  std::optional<std::string> zap_unknown;  // -z: n-grams with this word (-u, !NULL) dropped
  bool binary = false;                     // -b
};

void run_hbuild(const HBuildJob& job, Reporter& rep);

}  // namespace ghtk
