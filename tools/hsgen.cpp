#include "tools/hsgen.h"

#include "htkio/base/error.h"
#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

void run_hsgen(const HSGenJob& job, Reporter& rep) {
  Dictionary dict;
  try {
    dict = Dictionary::load(job.dict_file);
  } catch (HtkError& e) {
    e.wrap(3413, "GenSentences: ReadDict failed");
    throw;
  }
  Lattice lat;
  try {
    lat = read_slf(job.lattice_file);
  } catch (HtkError& e) {
    e.wrap(3410, "GenSentences: ReadLattice failed");
    throw;
  }
  rep.print(generate_sentences(lat, dict, job.gen, job.lattice_file, job.dict_file).output);
}

}  // namespace ghtk
