// HHEd's JO and TI on pdfs (HTK's JoinSizeCommand and TiePDF): the
// streams of a list share one pool of `size` Gaussians, the heaviest of
// their components (the heaviest split again while the pool is short),
// made macros name1..nameN; each stream's weights come from its old
// mixture's likelihood of each pool mean, floored at floor * MINMIX.
#pragma once
#include <string>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/itemlist.h"

namespace ghtk {

class Reporter;

struct JoinSettings {
  int size = 0;      // JO size (0: not set)
  float floor = 0;   // JO floor, in units of MINMIX
};

// HtkError 2634 if JO was not given or the floor is too high, 2630 for
// streams of different sizes.
void tie_pdfs(HmmSet& hs, const ItemList& streams, const std::string& name, const JoinSettings& js,
              Reporter& rep);

}  // namespace ghtk
