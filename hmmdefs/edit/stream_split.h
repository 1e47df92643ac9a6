// HHEd's SS and SU: a single-stream set split into independent data
// streams (HTK's SplitStreamCommand and SplitStreams): each Gaussian's
// mean and covariance sliced into the streams' parts, with SS's standard
// widths putting the energies (_E or _0 and their deltas) in a stream of
// their own; the variance floor split the same way; stream weights 1.
#pragma once
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Reporter;

// SS's widths for n streams of the set's kind and vector size; *simple is
// false when the energies must be gathered into the last stream. HtkError
// 2641 when the kind cannot be split so.
std::vector<int> standard_stream_widths(const HmmSet& hs, int n, bool* simple);

// Splits every state; returns how many. HtkError 2640 for a set with
// several streams already, shared Gaussians, means or variances, or
// covariances other than diagonal or full; 2630 when the widths do not
// add up to the vector size.
int split_streams(HmmSet& hs, const std::vector<int>& widths, bool simple, Reporter& rep);

// HHEd's SW s n: stream s (1-based) of every Gaussian gets width n, its
// means padded with 0 and variances with 1 (or cut), the variance floor
// padded with 0; returns how many Gaussians. HtkError 7399 for a full
// covariance (HTK resizes its inverse), 2640 for other kinds.
int set_stream_width(HmmSet& hs, int s, int n, Reporter& rep);

}  // namespace ghtk
