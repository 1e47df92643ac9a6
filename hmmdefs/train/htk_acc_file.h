// HTK's HERest accumulator files (HTrain DumpAccs / LoadAccs), so that
// "HERest -p N" runs of HTK and of GraspHTK can be merged by either tool.
//
// Per physical model, in HTK's macro table order: its name (quoted, then a
// newline), its number of examples, then for each structure met for the
// first time in the scan (state, mixture component, mean and variance
// vectors, transition matrix) its accumulator: weights then occupation;
// mean sums then occupation; variance sums then occupation; the N x N
// transition counts then the N state occupations; then the marker 123456.
// At the end the total log probability and the number of frames. Means and
// variances are accumulated around the current means, as in our totals.
// Numbers are single precision: big-endian binary (natural order with
// NATURALWRITEORDER / NATURALREADORDER), or " %e" text when
// HTRAIN: BINARYACCFORMAT = F (the totals at the end follow HERest's own
// BINARYACCFORMAT, as in HTK).
#pragma once
#include <string>

#include "hmmdefs/train/accumulators.h"
#include "hmmdefs/train/flat_set.h"

namespace ghtk {

struct HtkAccFormat {
  bool binary = true;          // the accumulators (HTRAIN: BINARYACCFORMAT)
  bool totals_binary = true;   // the closing totals (HEREST: BINARYACCFORMAT)
  bool natural_write = false, natural_read = false;
  bool means = true, vars = true;  // the file holds mean / variance sums (-u m / v)
};

// True when data starts as an HTK accumulator file (a quoted model name).
bool looks_like_htk_accs(const std::string& data);

// The set's models must be in HTK's scan (macro table) order, as
// Trainer builds them.
std::string format_htk_accs(const fb::FlatSet& set, const AccLayout& layout,
                            const AccTotals& totals, const HtkAccFormat& f);
// Throws HtkError 7150 (HTK's CheckPName / CheckMarker) when the file does
// not match the models, 7350 when it is truncated or malformed.
AccTotals parse_htk_accs(const std::string& data, const std::string& path, const fb::FlatSet& set,
                         const AccLayout& layout, const HtkAccFormat& f);

}  // namespace ghtk
