// HTK's LinXForm: a linear transform of vectors, block diagonal, with an
// optional bias, used by input transforms (~j, input_xform.h) and by the
// adaptation transforms of HERest -u a (~a, hmmdefs/adapt).
//
// Numbers are stored as HTK stores them (single precision) so that
// writing reproduces HTK's files digit for digit.
#pragma once
#include <vector>

namespace ghtk {

// One block of a block-diagonal transform: rows x cols, row-major.
struct XFormBlock {
  int rows = 0, cols = 0;
  std::vector<float> m;
};

// HTK's LinXForm: <VECSIZE>, <OFFSET> <BIAS>, <LOGDET>, <BLOCKINFO>,
// <BLOCK>s and an optional variance floor.
struct LinXForm {
  int vec_size = 0;
  std::vector<float> bias;         // empty: no <OFFSET>
  float log_det = 0.0f;            // 0: no <LOGDET> (HTK writes it only if set)
  std::vector<int> block_size;     // <BLOCKINFO> n b1..bn
  std::vector<XFormBlock> blocks;  // block i (1-based in files) at i-1
  std::vector<float> var_floor;    // empty: no <VARIANCE>
};

}  // namespace ghtk
