// Context-dependent model sets from monophones, as HHEd's CL: each model
// of a new HMM list is a copy of the current model of the same name, or of
// its base model (the name without its left "x-" and right "+y" contexts);
// structures that are macros stay shared.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

// HTK's TriStrip: the name without "left-" (up to the first '-') and
// "+right" (from the last '+').
std::string base_phone(const std::string& name);

// HTK's FindBaseModel for monophones: the logical model base_phone(name)
// of hs (list: the HMM list being read). HtkError 2635 when there is none.
HmmDef& base_model(HmmSet& hs, const std::string& name, const std::vector<HmmListEntry>& list);

// HHEd's CL: the models of hs become those of `list` (HMM-list entries).
void clone_to_list(HmmSet& hs, const std::vector<HmmListEntry>& list);

// HHEd's MT: the models of hs become those of `list`: a triphone A-B+C is
// a copy of the biphone B+C with state 2 of A-B (one physical model per
// pair of biphones), any other name a copy of the model of that name.
// HtkError 2635 for a biphone or model that is missing.
struct TriphoneCounts {
  int triphones = 0, others = 0;
};
TriphoneCounts make_triphones(HmmSet& hs, const std::vector<HmmListEntry>& list);

}  // namespace ghtk
