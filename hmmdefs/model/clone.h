// Copies of model structures, as HTK's Clone* functions. With sharing off
// (clone_vec, clone_pdf, clone_state) the copy is no macro and shares
// nothing with the original; clone_hmm_shared shares what is a macro and
// copies the rest.
#pragma once
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

VecPtr clone_vec(const VecPtr& v);
MixPdfPtr clone_pdf(const MixPdf& p);
StatePtr clone_state(const StateInfo& s);
// HTK's CloneHMM with sharing on: tgt gets src's states, transition
// matrix and durations, the macros among them (at any level) shared, the
// other structures copied.
void clone_hmm_shared(const HmmDef& src, HmmDef& tgt);
// HTK's CloneState with sharing on: a macro state itself, else a copy
// sharing the macros inside it.
StatePtr clone_state_shared(const StatePtr& s);

}  // namespace ghtk
