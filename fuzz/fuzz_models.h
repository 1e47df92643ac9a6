// A small model set for the fuzz targets that edit or train models: two
// 2-dimensional models (3 and 2 emitting states, one with two mixture
// components), read from MMF text as the tools read it.
#pragma once
#include "hmmdefs/model/hmmset.h"

namespace ghtk::fuzz {

HmmSet small_model_set();

}  // namespace ghtk::fuzz
