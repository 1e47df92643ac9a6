// Observations split into streams, as HParm's SetStreamWidths,
// ExtractObservation, ExplainObservation and PrintObservation do (HList -n,
// -o and its listing use them).
#pragma once
#include <string>
#include <vector>

#include "htkio/parm/parm.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

struct StreamLayout {
  ParmKind kind = 0;
  std::vector<int> widths;  // one per stream
  bool energy_separate = false;  // energy terms form the last stream (HTK's eSep)
  bool discrete = false;         // DISCRETE: one VQ index per stream
};

// The standard split of vectors of `vec_size` components (after _N) into
// n_streams. Throws HtkError 6372 when the kind cannot be split so.
StreamLayout stream_widths(ParmKind kind, int vec_size, int n_streams);

// HParm's SetStreamWidths for a model set whose stream widths are given:
// true when they are the standard split of `kind` with the energies in a
// stream of their own (HTK's eSep); the observations must then be put in
// stream order (to_stream_order). Other widths split vectors by position.
bool energy_stream_separate(ParmKind kind, int vec_size, const std::vector<int>& widths);

// The observations (without any _N energy) with each frame's components in
// stream order, as HParm's ExtractObservation gives them to the models:
// with the energies in a stream of their own they are moved, block by
// block, after the other components; otherwise frames are left as they are.
void to_stream_order(FrameMatrix& frames, ParmKind kind, const std::vector<int>& widths);

// Splits one row of the converted table (still holding any _N energy) into
// per-stream vectors; out must have one vector per stream (resized here).
void extract_observation(const float* row, const StreamLayout& L,
                         std::vector<std::vector<float>>& out);

// HList -o: the names of the components, items_per_line per line.
std::string explain_observation(const StreamLayout& L, int items_per_line);
// One observation as HList prints it ("%8.3f" values, "N:" or "N.s:"
// prefixes padded to 6). The VQ symbols of a DISCRETE or _V observation
// are vq, or when vq is empty each stream's first value (a DISCRETE row).
std::string print_observation(long index, const StreamLayout& L,
                              const std::vector<std::vector<float>>& v, int items_per_line,
                              const std::vector<int>& vq = {});

}  // namespace ghtk
