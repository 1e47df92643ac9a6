// HHEd's TI and UT (HTK's TieCommand and UntieCommand): tying items of one
// type (states, transition matrices, mixture components, means, variances)
// to one shared structure named by a macro, and giving tied items their
// own copies again.
#pragma once
#include <string>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/itemlist.h"

namespace ghtk {

class Reporter;

// TI: the items share one structure, macro `name`: states the typical one
// (largest sum of gConsts), matrices and components the first, means
// their average, variances their maximum. HtkError 2630 for vectors of
// different sizes, 2640 for a type that cannot be tied.
void tie_items(HmmSet& hs, const ItemList& items, const std::string& name, Reporter& rep);

// UT: each item gets its own copy while others still use the macro; the
// last user keeps it, no longer as a macro. HtkError 2640 for joined
// models or pdfs and other types.
void untie_items(HmmSet& hs, const ItemList& items, Reporter& rep);

}  // namespace ghtk
