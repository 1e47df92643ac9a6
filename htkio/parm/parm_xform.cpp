#include "htkio/parm/parm_xform.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/coding/cepstrum.h"
#include "htkio/coding/lpc.h"

namespace ghtk {
namespace {

[[noreturn]] void bad(const char* what, ParmKind k) {
  raise(6322, strf("XformBase: Bad %s %s", what, kind_to_string(k).c_str()));
}

}  // namespace

StaticTransform::StaticTransform(ParmKind cur, ParmKind tgt, int num_ceps, int lifter)
    : cur_(base_kind(cur)), tgt_(base_kind(tgt)), num_ceps_(num_ceps), lifter_(lifter) {
  if (cur_ == tgt_) return;
  bool ok = false;
  switch (cur_) {
    case LPC: ok = tgt_ == LPREFC || tgt_ == LPCEPSTRA; break;
    case LPREFC: ok = tgt_ == LPC || tgt_ == LPCEPSTRA; break;
    case LPCEPSTRA: ok = tgt_ == LPC || tgt_ == LPREFC; break;
    case MELSPEC: ok = tgt_ == FBANK || tgt_ == MFCC; break;
    case FBANK: ok = tgt_ == MELSPEC || tgt_ == MFCC; break;
    default: bad("source", cur_);
  }
  if (!ok) bad("target", tgt_);
}

void StaticTransform::lifter(float* c, int n, bool undo) {
  if (lifter_ <= 0) return;
  if (int(win_.size()) < n) win_ = lifter_window(lifter_, n);
  apply_lifter(win_, c, n, undo);
}

void StaticTransform::lpc_to_refc(float* p, int d) {
  a_.assign(p, p + d);  // current filter, 0-based a_[i-1] = a[i]
  b_.assign(d, 0.0f);
  for (int i = d; i >= 1; --i) {
    float ki = -a_[i - 1];
    p[i - 1] = ki;
    float x = 1 - ki * ki;
    for (int j = 1; j < i; ++j) b_[j - 1] = (a_[j - 1] + ki * a_[i - j - 1]) / x;
    for (int j = 1; j < i; ++j) a_[j - 1] = b_[j - 1];
  }
}

void StaticTransform::refc_to_lpc(float* p, int d) {
  a_.assign(d, 0.0f);
  b_.assign(d, 0.0f);
  for (int i = 1; i <= d; ++i) {
    float ki = p[i - 1];
    b_[i - 1] = -ki;
    for (int j = 1; j < i; ++j) b_[j - 1] = a_[j - 1] - ki * a_[i - j - 1];
    for (int j = 1; j <= i; ++j) a_[j - 1] = b_[j - 1];
  }
  std::copy(a_.begin(), a_.end(), p);
}

void StaticTransform::lpc_to_cep(float* p, int d) {
  const int n_c = num_ceps_;
  if (n_c > d) raise(6322, "XformLPC2LPCEPSTRA: lp cep size cannot exceed lpc vec");
  b_.assign(n_c, 0.0f);
  lpc_to_cepstrum(p, b_.data(), n_c);
  lifter(b_.data(), n_c, false);
  std::copy(b_.begin(), b_.end(), p);
}

void StaticTransform::cep_to_lpc(float* p, int d) {
  b_.assign(p, p + d);
  lifter(b_.data(), d, true);
  a_.assign(d, 0.0f);
  for (int n = 1; n <= d; ++n) {
    float sum = 0.0f;
    for (int i = 1; i < n; ++i) sum = sum + (n - i) * a_[i - 1] * b_[n - i - 1];
    a_[n - 1] = -(b_[n - 1] + sum / n);
  }
  std::copy(a_.begin(), a_.end(), p);
}

void StaticTransform::fbank_to_mfcc(float* p, int d) {
  const int n_c = num_ceps_;
  if (n_c > d) raise(6322, "XformFBANK2MFCC: mfcc size cannot exceed fbank size");
  if (!dct_ || dct_chans_ != d) {
    dct_ = std::make_shared<CepstrumDct>(d, n_c);
    dct_chans_ = d;
  }
  b_.assign(n_c, 0.0f);
  dct_->apply(p, b_.data());
  lifter(b_.data(), n_c, false);
  std::copy(b_.begin(), b_.end(), p);
}

int StaticTransform::apply(float* row, int d, int n_used) {
  int d_new = d;
  switch (cur_) {
    case LPC:
      if (tgt_ == LPREFC) lpc_to_refc(row, d);
      else { lpc_to_cep(row, d); d_new = num_ceps_; }
      break;
    case LPREFC:
      refc_to_lpc(row, d);
      if (tgt_ == LPCEPSTRA) { lpc_to_cep(row, d); d_new = num_ceps_; }
      break;
    case LPCEPSTRA:
      cep_to_lpc(row, d);
      if (tgt_ == LPREFC) lpc_to_refc(row, d);
      break;
    case MELSPEC:
    case FBANK:
      if (cur_ == MELSPEC) {  // to log filterbank, floored at 1
        for (int i = 0; i < d; ++i) row[i] = float(std::log(double(std::max(row[i], 1.0f))));
      }
      if (tgt_ == MELSPEC) {
        for (int i = 0; i < d; ++i) row[i] = float(std::exp(double(row[i])));
      } else if (tgt_ == MFCC) {
        fbank_to_mfcc(row, d);
        d_new = num_ceps_;
      }
      break;
    default:
      break;
  }
  if (d_new < d) {  // fewer cepstra than inputs: close the gap
    std::memmove(row + d_new, row + d, sizeof(float) * (n_used - d));
    n_used -= d - d_new;
  }
  return n_used;
}

}  // namespace ghtk
