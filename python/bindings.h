// The parts of the grasphtk module, one per concern; module.cpp calls
// them in order (errors first: the others' functions raise HtkError).
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "htkio/base/config.h"
#include "htkio/parm/parm.h"

namespace ghtk::py {

namespace pb = pybind11;

// Frames x dim float32 arrays as HTK holds observations.
using FrameArray = pb::array_t<float, pb::array::c_style | pb::array::forcecast>;

void bind_errors(pb::module_& m);
void bind_parm(pb::module_& m);
void bind_labels(pb::module_& m);
void bind_models(pb::module_& m);
void bind_decoder(pb::module_& m);
void bind_forward_backward(pb::module_& m);

// A configuration from Python: None (empty), a config file path, or a dict
// of "NAME" / "MODULE: NAME" to values, as a config file would set them.
Config make_config(const pb::object& config);

// A copy of a 2-D array as observations (kind and period as given).
// HtkError 6352 for an array that is not frames x dim.
Observations observations_from(const FrameArray& data, ParmKind kind, int64_t period);
// A copy of the frames as a new array.
FrameArray frames_array(const FrameMatrix& data);

}  // namespace ghtk::py
