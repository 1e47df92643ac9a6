// The HPARM configuration of speech coding (HTK's IOConfig coding fields)
// and HTK's checks of it (ValidCodeParms).
#pragma once
#include <string>
#include <vector>

#include "htkio/base/config.h"

namespace ghtk {

// The analyses HTK codes a waveform into (the base of TARGETKIND).
enum class Analysis { Lpc, LpRefc, LpCepstra, MelSpec, FBank, Mfcc, Plp };

inline bool is_lpc_analysis(Analysis a) {
  return a == Analysis::Lpc || a == Analysis::LpRefc || a == Analysis::LpCepstra;
}

// What one frame holds: the statics of the analysis, then c0 (_0), then
// log energy (_E), HTK's order.
struct CodingTarget {
  Analysis analysis = Analysis::Mfcc;
  bool energy = false;  // _E
  bool zeroth = false;  // _0
};

struct CodingOptions {
  double source_rate = 0.0;    // SOURCERATE, 100 ns; 0 = the file's own
  double target_rate = 0.0;    // TARGETRATE, the frame period
  double window_size = 256000.0;  // WINDOWSIZE
  bool zero_mean_source = false;  // ZMEANSOURCE (per frame, as HParm)
  bool use_hamming = true;        // USEHAMMING
  double preemphasis = 0.97;      // PREEMCOEF
  bool use_power = false;         // USEPOWER
  int num_chans = 20;             // NUMCHANS
  double lo_freq = -1.0, hi_freq = -1.0;  // LOFREQ, HIFREQ (-1 = none)
  double warp_freq = 1.0;                 // WARPFREQ (VTLN factor)
  double warp_lower_cutoff = 0.0, warp_upper_cutoff = 0.0;  // WARPLCUTOFF, WARPUCUTOFF
  int lpc_order = 12;             // LPCORDER
  double compress_fact = 0.33;    // COMPRESSFACT (PLP)
  int cep_lifter = 22;            // CEPLIFTER
  int num_ceps = 12;              // NUMCEPS
  double cep_scale = 1.0;         // CEPSCALE (MFCC, PLP)
  bool raw_energy = true;         // RAWENERGY
  bool normalise_energy = true;   // ENORMALISE (over the whole file)
  double energy_scale = 0.1;      // ESCALE
  double sil_floor = 50.0;        // SILFLOOR (dB)
  bool double_fft = false;        // DOUBLEFFT

  // Reads the variables (module HPARM). Settings HTK has and we do not
  // implement are errors rather than silently different output: ADDDITHER,
  // V1COMPAT, USESILDET (HtkError 6371). MATTRANFN is the front end's
  // (feature_xform.h), applied after coding.
  static CodingOptions from_config(const Config& cfg);

  // HTK's ValidCodeParms for coding a source of sample_period (100 ns) into
  // `target`: HtkError 6371 for an unlikely value (rates, window, order,
  // channels, band edges, NUMCEPS above NUMCHANS or LPCORDER, lifter, warp
  // factor and cut-offs), 6321 for c0 with an LPC analysis. Returns HTK's
  // warnings (number 6371): PLP on a magnitude (not power) spectrum.
  std::vector<std::string> check(const CodingTarget& target, double sample_period) const;
};

}  // namespace ghtk
