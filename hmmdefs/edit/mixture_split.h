// HHEd's MU (HTK's MixUpCommand): the streams of a list of items get more
// Gaussian components. A component is split into two with half its weight
// and means moved by +-0.2 standard deviations; the one split is the
// heaviest, counting weight minus the times it was split already, and
// components whose gConst is over 4 deviations below the set's mean are
// avoided (warning 2637). Defunct components (weight <= MINMIX) are
// restored first when the target needs them.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/itemlist.h"

namespace ghtk {

class Reporter;

// target > 0: components per stream; target < 0: -target more per stream.
// HtkError 2640 for a covariance that is not diagonal, 2697 when the
// heaviest component is defunct. Returns the gConst threshold it used
// (HTK keeps it for later splits by PS).
float mix_up(HmmSet& hs, const ItemList& streams, int target, Reporter& rep);

// How often each Gaussian was split (HTK keeps the count in the Gaussian's
// hook); the Gaussians counted are kept alive so that no new one takes an
// old one's address.
struct SplitCounts {
  std::unordered_map<const MixPdf*, int> n;
  std::vector<MixPdfPtr> kept;
};

// HTK's SplitMix: two halves of mi, means moved by +-0.2 standard
// deviations (diagonal covariances).
void split_gaussian(const MixtureElem& mi, MixtureElem& m1, MixtureElem& m2);

// HTK's UpMix from the current size to m components, the heaviest split
// first (gConsts below gthresh avoided, warning 2637), counts kept in
// `counts` across calls.
void up_mix_stream(StreamElem& ste, const std::string& hname, int m, float gthresh,
                   SplitCounts& counts, Reporter& rep);

}  // namespace ghtk
