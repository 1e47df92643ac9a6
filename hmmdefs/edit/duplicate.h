// HHEd's DP (HTK's DuplicateCommand): every model is copied under a new
// name (the id appended to the name, before the right context "+x" if
// any); macros of the given types are copied too (named macro+id) and the
// copies use them, macros of other types stay shared with the originals.
// As in HTK 3.4.1, vector and matrix macro types that are in use cannot be
// duplicated (error 2692); states (s) and Gaussians (m) can.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Reporter;

struct DupCounts {
  int logical = 0, physical = 0;
};

// One id's copy of the set (HTK's loop body for that id). `table` is the
// macro table as it was before the first id: HTK marks what DP made until
// the command ends, so later ids copy only the original set.
DupCounts duplicate_set(HmmSet& hs, const std::vector<MacroEntry*>& table, const std::string& types,
                        const std::string& id, Reporter& rep);

}  // namespace ghtk
