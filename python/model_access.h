// Finding the parts of a model set by the numbers HTK's files use: models
// by logical name, states 2..N-1 (emitting), streams and mixtures from 1.
// A name not in the set is HtkError 7020; a number out of range is a
// Python IndexError.
#pragma once
#include <string>

#include "hmmdefs/model/hmmset.h"

namespace ghtk::py {

HmmDef& find_model(HmmSet& hs, const std::string& model);
const HmmDef& find_model(const HmmSet& hs, const std::string& model);
StateInfo& find_state(HmmSet& hs, const std::string& model, int state);
StreamElem& find_stream(HmmSet& hs, const std::string& model, int state, int stream);
MixPdf& find_mixture(HmmSet& hs, const std::string& model, int state, int stream, int mixture);

}  // namespace ghtk::py
