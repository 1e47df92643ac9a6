// HHEd's HK TIEDHS (HTK's ConvertCont2Tied): every distinct Gaussian of
// stream s joins one pool, sorted by macro name (shorter names first) and
// renamed ~m "NAME_s_1".."NAME_s_M" (NAME: TIEDMIXNAME, default TM); each
// stream's weights over the pool are its old weights (or, when its size
// differs from the pool's, its old mixture's likelihood of each pool
// mean), those below floor * MINMIX * M of the best set to floor * MINMIX
// and the rest normalised to make the sum 1. The other ~m macros go.
#pragma once
#include <string>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

// Returns the number of streams rebuilt. HtkError 2634 when the floor
// takes 0.9 of the mass, 2691 without a positive weight, 2693 when a
// Gaussian of the pool is missing from a stream of the pool's size.
int convert_to_tied(HmmSet& hs, const std::string& name, float join_floor);

}  // namespace ghtk
