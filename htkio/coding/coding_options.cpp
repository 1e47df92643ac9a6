#include "htkio/coding/coding_options.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

void reject(const char* name, bool set) {
  if (set) raise(6371, strf("CodingOptions: %s is not supported by GraspHTK's coding", name));
}

}  // namespace

CodingOptions CodingOptions::from_config(const Config& cfg) {
  const char* m = "HPARM";
  CodingOptions o;
  o.source_rate = cfg.float_or(m, "SOURCERATE", o.source_rate);
  o.target_rate = cfg.float_or(m, "TARGETRATE", o.target_rate);
  o.window_size = cfg.float_or(m, "WINDOWSIZE", o.window_size);
  o.zero_mean_source = cfg.bool_or(m, "ZMEANSOURCE", o.zero_mean_source);
  o.use_hamming = cfg.bool_or(m, "USEHAMMING", o.use_hamming);
  o.preemphasis = cfg.float_or(m, "PREEMCOEF", o.preemphasis);
  o.use_power = cfg.bool_or(m, "USEPOWER", o.use_power);
  o.num_chans = static_cast<int>(cfg.int_or(m, "NUMCHANS", o.num_chans));
  o.lo_freq = cfg.float_or(m, "LOFREQ", o.lo_freq);
  o.hi_freq = cfg.float_or(m, "HIFREQ", o.hi_freq);
  o.warp_freq = cfg.float_or(m, "WARPFREQ", o.warp_freq);
  o.warp_lower_cutoff = cfg.float_or(m, "WARPLCUTOFF", o.warp_lower_cutoff);
  o.warp_upper_cutoff = cfg.float_or(m, "WARPUCUTOFF", o.warp_upper_cutoff);
  o.lpc_order = static_cast<int>(cfg.int_or(m, "LPCORDER", o.lpc_order));
  o.compress_fact = cfg.float_or(m, "COMPRESSFACT", o.compress_fact);
  o.cep_lifter = static_cast<int>(cfg.int_or(m, "CEPLIFTER", o.cep_lifter));
  o.num_ceps = static_cast<int>(cfg.int_or(m, "NUMCEPS", o.num_ceps));
  o.cep_scale = cfg.float_or(m, "CEPSCALE", o.cep_scale);
  o.raw_energy = cfg.bool_or(m, "RAWENERGY", o.raw_energy);
  o.normalise_energy = cfg.bool_or(m, "ENORMALISE", o.normalise_energy);
  o.energy_scale = cfg.float_or(m, "ESCALE", o.energy_scale);
  o.sil_floor = cfg.float_or(m, "SILFLOOR", o.sil_floor);
  o.double_fft = cfg.bool_or(m, "DOUBLEFFT", o.double_fft);
  reject("ADDDITHER", cfg.float_or(m, "ADDDITHER", 0.0) != 0.0);
  reject("V1COMPAT", cfg.bool_or(m, "V1COMPAT", false));
  reject("USESILDET", cfg.bool_or(m, "USESILDET", false));
  return o;
}

std::vector<std::string> CodingOptions::check(const CodingTarget& t, double src) const {
  std::vector<std::string> warnings;
  auto unlikely = [](const std::string& what) { raise(6371, "ValidCodeParms: " + what); };
  if (src <= 0.0 || src > 10000000.0) unlikely(strf("src frame rate %f unlikely", src));
  if (target_rate <= src || target_rate > 10000000.0)
    unlikely(strf("parm frame rate %f unlikely", target_rate));
  if (window_size < target_rate || window_size > target_rate * 100.0)
    unlikely(strf("window duration %f unlikely", window_size));
  if (preemphasis < 0.0 || preemphasis > 1.0) unlikely(strf("preEmph %f illegal", preemphasis));
  int order = 0;
  if (is_lpc_analysis(t.analysis)) {
    order = lpc_order;
    if (order < 2 || order > 1000) unlikely(strf("unlikely lpc order %d", lpc_order));
    if (t.zeroth) raise(6321, "ValidCodeParms: cannot have C0 with lpc");
  } else {
    order = num_chans;
    if (order < 2 || order > 1000) unlikely(strf("unlikely num channels %d", num_chans));
    if (lo_freq > hi_freq || hi_freq > 0.5e7 / src)
      unlikely(strf("bad band-pass filter freqs %.1f .. %.1f", lo_freq, hi_freq));
    if (t.analysis == Analysis::Plp) {
      order = lpc_order;
      if (order < 2 || order > 1000) unlikely(strf("unlikely lpc order %d", lpc_order));
      if (!use_power) warnings.push_back("ValidCodeParms: Using linear spectrum with PLP");
      if (compress_fact >= 1.0 || compress_fact <= 0.0)
        unlikely(strf("Compression factor (%f) should have a value between 0 and 1",
                      compress_fact));
    }
  }
  if (t.analysis == Analysis::LpCepstra || t.analysis == Analysis::Mfcc ||
      t.analysis == Analysis::Plp) {
    if (num_ceps < 2 || num_ceps > order) unlikely(strf("unlikely num cep coef %d", num_ceps));
    if (cep_lifter < 0 || cep_lifter > 1000) unlikely(strf("unlikely cep lifter %d", cep_lifter));
  }
  if (warp_freq < 0.5 || warp_freq > 2.0) unlikely(strf("unlikely warping factor %f", warp_freq));
  if (warp_freq != 1.0 && (warp_lower_cutoff == 0.0 || warp_upper_cutoff == 0.0 ||
                           warp_lower_cutoff > warp_upper_cutoff))
    unlikely(strf("invalid warping cut-off frequencies %f %f", warp_lower_cutoff,
                  warp_upper_cutoff));
  return warnings;
}

}  // namespace ghtk
