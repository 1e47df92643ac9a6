// HHEd item lists (HTK's HUtil PItemList), such as
//   {*.state[2-4].mix}   {(aa,b*).transP}   {SIL.state[2].mix[1].mean}
// A list names structures of an HMM set; all items of one list have one
// type: h (models), t (transition matrices), s (states), p (a state's
// stream pdf), m (mixture components), u (means), v (variances).
// Items come in HTK's order (HTK builds its lists by prepending, so the
// last match comes first); commands that pick "the first item" depend on it.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

struct Item {
  HmmDef* hmm = nullptr;  // owner
  int state = 0;          // HTK state number 2..N-1 (0: none)
  int stream = 0;         // 1-based (0: none)
  int mix = 0;            // 1-based (0: none)
  StateInfo& state_info() const { return *hmm->states[state - 1]; }
  StreamElem& stream_elem() const { return state_info().streams[stream - 1]; }
  MixtureElem& mix_elem() const { return stream_elem().mix[mix - 1]; }
};

struct ItemList {
  char type = ' ';
  std::vector<Item> items;
  bool empty() const { return items.empty(); }
};

// Parses the item list starting at text[pos] (leading white space
// allowed) and leaves pos after the closing '}'. `type` is the type the
// command requires (' ' for any). HtkError 7230 on a syntax error (the
// message shows the list so far), 7231 on mixed types.
// Model names are logical ones, or physical ones with `physical` (HTK's
// SetParsePhysicalHMM, as base classes read them).
ItemList parse_item_list(const std::string& text, size_t& pos, HmmSet& hs, char type = ' ',
                         bool physical = false);

}  // namespace ghtk
