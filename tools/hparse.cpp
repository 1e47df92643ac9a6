#include "tools/hparse.h"

#include <cstdio>

#include "htkio/base/files.h"
#include "htkio/slf/slf.h"

namespace ghtk {

void run_hparse(const HParseJob& job, Reporter& rep) {
  CompiledGrammar out;
  try {
    out = compile_grammar(read_file(job.grammar_file, 3110, "InitScan", "Cannot open Network Defn file"), job.grammar_file,
                          job.grammar, &rep);
  } catch (const GrammarError& e) {
    std::fprintf(stderr, "%s\n", e.caret().c_str());
    throw;
  }
  if (!job.dict_file.empty()) {
    if (out.num_word_begin > 0)
      write_file_atomic(job.dict_file, out.dict.format(), 3114);
    else
      rep.warning(3132, "ConvertHParseNetwork: Dict. would be empty: not written");
  }
  SlfWriteOptions w;
  w.lm = job.lm;
  w.binary = job.binary;
  write_slf(job.lattice_file, out.lattice, w);
}

}  // namespace ghtk
