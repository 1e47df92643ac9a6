// HHEd's MU (HTK's MixUpCommand): the streams of a list of items get more
// Gaussian components. A component is split into two with half its weight
// and means moved by +-0.2 standard deviations; the one split is the
// heaviest, counting weight minus the times it was split already, and
// components whose gConst is over 4 deviations below the set's mean are
// avoided (warning 2637). Defunct components (weight <= MINMIX) are
// restored first when the target needs them.
#pragma once
#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/itemlist.h"

namespace ghtk {

class Reporter;

// target > 0: components per stream; target < 0: -target more per stream.
// HtkError 2640 for a covariance that is not diagonal, 2697 when the
// heaviest component is defunct.
void mix_up(HmmSet& hs, const ItemList& streams, int target, Reporter& rep);

}  // namespace ghtk
