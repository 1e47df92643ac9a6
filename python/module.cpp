// The grasphtk Python module: HTK files, model sets, scoring, decoding and
// forward-backward, over the GraspHTK libraries.
#include "python/bindings.h"

PYBIND11_MODULE(grasphtk, m) {
  m.doc() = "GraspHTK: HTK 3.4.1-compatible files, models, decoding and training engines";
  ghtk::py::bind_errors(m);
  ghtk::py::bind_parm(m);
  ghtk::py::bind_labels(m);
  ghtk::py::bind_models(m);
  ghtk::py::bind_decoder(m);
  ghtk::py::bind_forward_backward(m);
}
