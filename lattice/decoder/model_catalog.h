// The models a network expansion may use (network.h's ModelCatalog) for a
// loaded HMM set as the decoder holds it: each logical name's physical
// model and whether it is a tee model, the list's logical names, and the
// order HTK's HVite first reads names in (HMM list lines, logical then
// physical, then each dictionary entry), which numbers the contexts.
#pragma once
#include "hmmdefs/model/hmmset.h"
#include "htkio/dict/dict.h"
#include "lattice/decoder/decoder_models.h"
#include "lattice/network/network.h"

namespace ghtk {

// models must outlive the catalog's lookup.
ModelCatalog model_catalog(const HmmSet& hs, const DecoderModels& models, const Dictionary& dict);

}  // namespace ghtk
