// Cross-word context expansion (HTK's ExpandWordNet with xc > 0): the
// first and last context-dependent model of every pronunciation is made
// once per left / right context that the lattice's neighbouring words
// give it, and each word end exists once per (left, right) context pair
// it is reached with; one-phone words get a crossbar of models, one per
// pair. Context-free units (sil, sp, ...) are skipped when contexts are
// found. Nodes and links are made in HTK's order, since the decoder's
// tie-breaking follows it.
#pragma once
#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"
#include "lattice/network/model_contexts.h"
#include "lattice/network/network.h"

namespace ghtk {

// models.cross() must be > 0. Errors as HTK: 8230 for a pronunciation
// without any context ("NewPronHolder: Every word must define some
// context"), 8231 for a missing model, 8232 for loops of !NULL nodes and
// unconnected ends, 8290/8291 for contexts that cannot be resolved.
Network expand_cross_word(const Lattice& lat, const Dictionary& dict, const ModelContexts& models,
                          const NetworkOptions& opt);

}  // namespace ghtk
