// HHEd's PS (HTK's PowerSizeCommand): every distinct stream gets a number
// of components proportional to its state's LS occupation raised to a
// power, scaled so that the average is the target, approached over the
// given number of iterations; streams grow by splitting (as MU) and shrink
// by merging (as MD). HTK prints its summary lines at any trace level.
#pragma once
#include <unordered_map>

#include "hmmdefs/edit/mixture_split.h"
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Reporter;

struct PowerSizeArgs {
  float avg_num_mix = 0, power = 0, its_remaining = 1;
};

// gthresh: the gConst threshold of the last MU (0 before any, as HTK);
// counts: the split counts kept between commands.
void power_size(HmmSet& hs, const std::unordered_map<const StateInfo*, float>& occ,
                const PowerSizeArgs& a, float gthresh, SplitCounts& counts, Reporter& rep);

}  // namespace ghtk
