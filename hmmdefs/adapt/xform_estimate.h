// Estimating an adaptation transform from a speaker's statistics (HTK's
// GenAdaptXForm): per base class (ADAPTKIND = BASE) or per regression-tree
// node with enough data (TREE), the statistics of its Gaussians are
// gathered into the row statistics G and k of the transform and solved:
// MLLRMEAN by inverting each row's G (HTK's InvSVD), CMLLR by HTK's
// row-by-row iterations. Numbers are rounded where HTK rounds them.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/adapt/adapt_settings.h"
#include "hmmdefs/adapt/speaker_stats.h"

namespace ghtk {

// What HTK prints while estimating (HADAPT: TRACE), for the driver.
struct XFormEstimateLog {
  std::vector<std::string> lines;
};

// The block sizes of class b's transform: BLOCKSIZE, else one block of
// the class's vector size.
std::vector<std::vector<int>> class_blocks(const BaseClass& bc, const AdaptSettings& s);

// A new transform of kind s.kind over the base classes of bc (or tree t's
// when s.adapt_kind is TREE; t may be null otherwise). Classes with too
// little data get no transform (assign 0). HtkError 999 for kinds other
// than MLLRMEAN and CMLLR.
AdaptXForm estimate_xform(const BaseClassPtr& bc, const RegTree* t, const SpeakerStats& st,
                          const AdaptSettings& s, XFormEstimateLog& log);

}  // namespace ghtk
