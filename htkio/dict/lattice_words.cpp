#include "htkio/dict/lattice_words.h"

#include "htkio/base/error.h"

namespace ghtk {

void require_words_in_dict(const Lattice& lat, const Dictionary& dict, const std::string& net_file,
                           const std::string& dict_file) {
  for (const Lattice& sub : lat.sublattices) require_words_in_dict(sub, dict, net_file, dict_file);
  const std::string files =
      net_file.empty() ? "" : " (network " + net_file + ", dictionary " + dict_file + ")";
  for (const SlfNode& n : lat.nodes)
    if (!n.sublat && n.word != "!NULL" && !dict.find(n.word))
      raise(8251, "ReadLattice: Word " + n.word + " not in dict" + files);
}

}  // namespace ghtk
