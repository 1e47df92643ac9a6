// Deep copies of model structures, as HTK's Clone* functions with sharing
// off: the copy is no macro and shares nothing with the original.
#pragma once
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

VecPtr clone_vec(const VecPtr& v);
MixPdfPtr clone_pdf(const MixPdf& p);
StatePtr clone_state(const StateInfo& s);

}  // namespace ghtk
