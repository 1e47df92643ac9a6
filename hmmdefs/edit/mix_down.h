// HHEd's MD (HTK's MixDownCommand and DownMix): the streams of a list of
// items lose their defunct components (weight <= MINMIX), then the pair of
// components whose merge costs least likelihood is merged, in place, until
// the target is reached (to one: the moment-matched Gaussian of them all).
// Only diagonal covariances.
#pragma once
#include <string>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/itemlist.h"

namespace ghtk {

class Reporter;

// Drops the defunct components of a stream as HTK does (the last one takes
// a dropped one's place); returns how many.
int remove_defunct(StreamElem& ste);
// HTK's DownMix in place to max_mix components. HtkError 2640 for a
// covariance that is not diagonal.
void down_mix(StreamElem& ste, const std::string& hname, int max_mix, Reporter& rep);
// MD target {items}: each stream once.
void mix_down(const ItemList& streams, int target, Reporter& rep);

}  // namespace ghtk
