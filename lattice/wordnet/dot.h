// Graphviz DOT export of a word network, so a grammar can be looked at:
// `GNet dot net.slf | dot -Tsvg > net.svg`.
#pragma once
#include <string>

#include "htkio/slf/slf.h"

namespace ghtk {

// Word nodes are ellipses labelled with the word, !NULL nodes small
// points, L= nodes boxes; the start and end nodes are drawn double; links
// with an LM score are labelled with it. Each sub-lattice is a cluster.
std::string format_dot(const Lattice& lat, const std::string& name = "net");

}  // namespace ghtk
