#include "python/model_access.h"

#include <pybind11/pybind11.h>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk::py {

namespace {

void check_range(const char* what, int i, int lo, int hi) {
  if (i < lo || i > hi)
    throw pybind11::index_error(strf("%s %d not in %d..%d", what, i, lo, hi));
}

}  // namespace

const HmmDef& find_model(const HmmSet& hs, const std::string& model) {
  const HmmDef* h = hs.find_logical(model);
  if (!h) raise(7020, "find_model: no model " + model + " in the set");
  return *h;
}

HmmDef& find_model(HmmSet& hs, const std::string& model) {
  return const_cast<HmmDef&>(find_model(static_cast<const HmmSet&>(hs), model));
}

StateInfo& find_state(HmmSet& hs, const std::string& model, int state) {
  HmmDef& h = find_model(hs, model);
  check_range("state", state, 2, h.num_states - 1);
  return h.state(state - 1);
}

StreamElem& find_stream(HmmSet& hs, const std::string& model, int state, int stream) {
  StateInfo& si = find_state(hs, model, state);
  check_range("stream", stream, 1, static_cast<int>(si.streams.size()));
  return si.streams[stream - 1];
}

MixPdf& find_mixture(HmmSet& hs, const std::string& model, int state, int stream, int mixture) {
  StreamElem& se = find_stream(hs, model, state, stream);
  check_range("mixture", mixture, 1, se.num_mix());
  return *se.mix[mixture - 1].pdf;
}

}  // namespace ghtk::py
