// HHEd's FA and FV (HTK's FloorAverageCommand and FloorVectorCommand): the
// variance floor macros ~v "varFloor<s>" are set, made if missing (in the
// last MMF loaded), and applied to every Gaussian unless APPLYVFLOOR = F
// (then warning 7023).
#pragma once
#include <string>
#include <unordered_map>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Reporter;

// FA scale: each stream's floor is scale times the average over the
// distinct states, weighted by their LS occupations, of the state's
// variance (of its whole mixture when it has several components).
// HtkError 2640 for a set that is not continuous and diagonal, 7023 for a
// floor macro of the wrong size.
void floor_variances_by_average(HmmSet& hs, const std::unordered_map<const StateInfo*, float>& occ,
                                float scale, bool apply, Reporter& rep);

// FV file: the varFloor<s> vectors of a macro file such as HCompV's vFloors
// (other macros in it are skipped). HtkError 2613 for a malformed file, a
// stream the set lacks or a width mismatch.
void load_variance_floors(HmmSet& hs, const std::string& text, const std::string& file, bool apply,
                          Reporter& rep);

}  // namespace ghtk
