#include "htkio/parm/waveform_source.h"

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/coding/wave_coder.h"
#include "htkio/wave/waveform.h"

namespace ghtk {
namespace {

// SOURCERATE: HParm's own (HPARM) overrides the header, then HWave's.
double source_period(const Config& cfg, double header_period) {
  const double parm_rate = cfg.float_or("HPARM", "SOURCERATE", 0.0);
  if (parm_rate > 0.0) return parm_rate;
  if (auto r = cfg.get_float("HWAVE", "SOURCERATE")) return *r;
  return header_period;
}

Analysis analysis_of(ParmKind tgt) {
  switch (base_kind(tgt)) {
    case LPC: return Analysis::Lpc;
    case LPREFC: return Analysis::LpRefc;
    case LPCEPSTRA: return Analysis::LpCepstra;
    case MELSPEC: return Analysis::MelSpec;
    case FBANK: return Analysis::FBank;
    case MFCC: return Analysis::Mfcc;
    case PLP: return Analysis::Plp;
    case WAVEFORM:
    case ANON:
      raise(6320, "OpenAsChannel: IOConfig tgt " + kind_to_string(tgt) +
                      " not a parameter kind for waveform input");
    default:
      raise(6321, "SetCodeStyle: Unknown style " + kind_to_string(base_kind(tgt)));
  }
}

}  // namespace

ParmSource read_waveform_source(const ExtName& x, const std::string& format, const Config& cfg) {
  if (auto sk = cfg.get_string("HPARM", "SOURCEKIND")) {
    const ParmKind want = kind_from_string(*sk);
    if (want != ANON && want != WAVEFORM)
      raise(6320, "OpenAsChannel: IOConfig src " + *sk + " not set for waveform input " +
                      x.logical);
  }
  const std::string bytes = read_file(x.physical, 6210, "OpenWaveInput");
  Waveform w = decode_waveform(bytes, format, WaveReadOptions::from_config(cfg), x.logical);
  const double period = source_period(cfg, w.sample_period);
  if (period <= 0.0)
    raise(6230, "OpenWaveInput: cannot determine sample period for " + x.logical);
  long first = 0, n = static_cast<long>(w.samples.size());
  if (x.has_segment()) {
    const long last = x.end < 0 ? n - 1 : x.end;
    if (x.start > last || last >= n)
      raise(6210, strf("OpenWaveInput: EXF segment [%ld,%ld] is not within %s (%ld samples)",
                       x.start, x.end, x.logical.c_str(), n));
    first = x.start;
    n = last - first + 1;
  }
  ParmSource src;
  src.name = x.logical;
  src.format = format == "WAVE" ? "WAV" : format;
  src.wave_period = period;
  src.header.n_samples = static_cast<int32_t>(n);
  src.header.sample_period = static_cast<int32_t>(period);
  src.header.samp_size = 2;
  src.header.kind = WAVEFORM;
  src.file_kind = WAVEFORM;
  src.dim = 1;
  src.obs.kind = WAVEFORM;
  src.obs.sample_period = static_cast<int64_t>(period);
  src.obs.data = Eigen::Map<const FrameMatrix>(w.samples.data() + first, n, 1);
  return src;
}

bool is_buffer_open_failure(const HtkError& e) {
  const std::string& text = e.frames().back().text;
  return (starts_with(text, "OpenWaveInput:") && e.code() != 6210) ||
         starts_with(text, "OpenAsChannel:") || e.code() == 6310;
}

HtkError& add_buffer_frames(HtkError& e) {
  const std::string& text = e.frames().back().text;
  if (e.code() == 6310) e.wrap(6313, "OpenAsChannel: OpenParmChannel failed");
  else if (!starts_with(text, "OpenAsChannel:")) e.wrap(6313, "OpenAsChannel: OpenWaveInput failed");
  return e.wrap(6316, "OpenBuffer: OpenAsChannel failed");
}

Observations code_waveform(const ParmSource& src, ParmKind target, const Config& cfg,
                           Reporter* rep) {
  CodingTarget t;
  t.analysis = analysis_of(target);
  t.energy = has(target, HASENERGY);
  t.zeroth = has(target, HASZEROC);
  const CodingOptions opt = CodingOptions::from_config(cfg);
  WaveCoder coder(opt, t, src.wave_period);
  if (rep)
    for (const std::string& w : coder.warnings()) rep->warning(6371, w);
  const float* samples = src.obs.data.data();
  const size_t n = static_cast<size_t>(src.obs.frames());
  Observations out;
  out.kind = base_kind(target) | (t.energy ? HASENERGY : 0) | (t.zeroth ? HASZEROC : 0);
  out.sample_period = static_cast<int64_t>(opt.target_rate);
  out.data.resize(coder.frames(n), coder.dim());
  coder.code(samples, n, out.data.data());
  return out;
}

}  // namespace ghtk
