// Where the parts of a parameter vector lie (HTK's FindSpans, TotalComps,
// NumEnergy): statics, c0, energy, then deltas, accelerations, thirds.
#pragma once
#include "htkio/parm/parmkind.h"

namespace ghtk {

// s[0..1] statics, s[2] c0, s[3] energy, s[4..5] deltas, s[6..7] accs,
// s[8..9] thirds; -1 where absent. Inclusive column indices.
struct Spans {
  int s[10];
};
Spans find_spans(ParmKind k, int size);
// Components of a vector of kind k with n_static static coefficients.
int total_comps(int n_static, ParmKind k);
// Energy-like components (E or C0 and their derivatives) of kind k.
int num_energy(ParmKind k);

}  // namespace ghtk
