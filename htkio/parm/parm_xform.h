// Changing the base kind of static coefficients, as HParm's XformBase does
// when a file is read as another kind: LPC <-> LPREFC <-> LPCEPSTRA (via
// LPC), MELSPEC <-> FBANK, FBANK/MELSPEC -> MFCC (DCT). Single precision
// where HTK uses it, so values match HTK's.
#pragma once
#include <memory>
#include <vector>

#include "htkio/parm/parmkind.h"

namespace ghtk {

class CepstrumDct;

class StaticTransform {
 public:
  // cur/tgt: base kinds (qualifiers ignored); num_ceps = NUMCEPS,
  // lifter = CEPLIFTER. Throws HtkError 6322 for a pair HTK cannot convert.
  StaticTransform(ParmKind cur, ParmKind tgt, int num_ceps, int lifter);
  // Rewrites the d statics at the start of row (n_used values in all);
  // returns the new n_used (cepstra may be fewer than the inputs). Throws
  // 6322 when more cepstra are asked for than there are inputs.
  int apply(float* row, int d, int n_used);
  bool identity() const { return cur_ == tgt_; }

 private:
  void lpc_to_refc(float* p, int d);
  void refc_to_lpc(float* p, int d);
  void lpc_to_cep(float* p, int d);
  void cep_to_lpc(float* p, int d);
  void fbank_to_mfcc(float* p, int d);
  void lifter(float* c, int n, bool undo);

  ParmKind cur_, tgt_;
  int num_ceps_, lifter_;
  std::vector<float> a_, b_, win_;  // scratch and the lifter window
  std::shared_ptr<const CepstrumDct> dct_;  // HTK's DCT for dct_chans_ channels
  int dct_chans_ = 0;
};

}  // namespace ghtk
