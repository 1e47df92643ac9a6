#include "tools/hsgen.h"

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/dict/dict.h"
#include "htkio/dict/lattice_words.h"
#include "htkio/slf/slf.h"

namespace ghtk {

void run_hsgen(const HSGenJob& job, Reporter& rep) {
  const Dictionary dict = with_frame(3413, "GenSentences: ReadDict failed",
                                     [&] { return Dictionary::load(job.dict_file); });
  const std::string text =
      read_file(job.lattice_file, 3410, "GenSentences", "Can't open lattice file");
  const Lattice lat = with_frame(3410, "GenSentences: ReadLattice failed", [&] {
    Lattice l = parse_slf(text, job.lattice_file);
    require_words_in_dict(l, dict, job.lattice_file, job.dict_file);
    return l;
  });
  rep.print(generate_sentences(lat, dict, job.gen, job.lattice_file, job.dict_file).output);
}

}  // namespace ghtk
