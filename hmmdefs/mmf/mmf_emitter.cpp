#include "hmmdefs/mmf/mmf_emitter.h"

namespace ghtk {

void MmfEmitter::lin_xform(const LinXForm& xf) {
  sym(Sym::VecSize);
  num(xf.vec_size);
  nl();
  if (!xf.bias.empty()) {
    sym(Sym::Offset);
    nl();
    sym(Sym::Bias);
    num(static_cast<short>(xf.bias.size()));
    nl();
    floats(xf.bias.data(), static_cast<int>(xf.bias.size()));
  }
  if (xf.log_det != 0.0f) {
    sym(Sym::LogDet);
    num(xf.log_det);
    nl();
  }
  sym(Sym::BlockInfo);
  num(static_cast<int>(xf.block_size.size()));
  for (int b : xf.block_size) num(b);
  nl();
  for (size_t i = 0; i < xf.blocks.size(); ++i) {
    const XFormBlock& b = xf.blocks[i];
    sym(Sym::Block);
    num(static_cast<int>(i + 1));
    nl();
    sym(Sym::XForm);
    num(static_cast<short>(b.rows));
    num(static_cast<short>(b.cols));
    nl();
    for (int r = 0; r < b.rows; ++r) floats(b.m.data() + static_cast<size_t>(r) * b.cols, b.cols);
  }
  if (!xf.var_floor.empty()) {
    sym(Sym::Variance);
    num(static_cast<short>(xf.var_floor.size()));
    nl();
    floats(xf.var_floor.data(), static_cast<int>(xf.var_floor.size()));
  }
}

}  // namespace ghtk
