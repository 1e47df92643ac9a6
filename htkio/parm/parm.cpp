// Reading HTK parameter files (HParm's OpenParmChannel and friends).
#include "htkio/parm/parm.h"

#include <cstdio>

#include "htkio/base/byte_order.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/parm/csv_import.h"
#include "htkio/parm/extname.h"
#include "htkio/parm/waveform_source.h"
#include "htkio/wave/waveform.h"

namespace ghtk {
namespace {

// HTK reads byte order from three modules (HSHELL for data, HWAVE for the
// header, HPARM for writing); with the usual global setting they agree.
bool order_flag(const Config& cfg, const char* name) {
  for (const char* m : {"HSHELL", "HWAVE", "HPARM"})
    if (auto b = cfg.get_bool(m, name)) return *b;
  return false;
}

std::string read_whole(const std::string& path, const std::string& shown) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) raise(6310, "OpenParmChannel: cannot open Parm File " + shown);
  std::string data;
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) raise(6310, "OpenParmChannel: cannot read Parm File " + shown);
  return data;
}

// Bytes per stored component for a file kind.
int component_bytes(ParmKind kind) {
  ParmKind b = base_kind(kind);
  if (b == WAVEFORM || b == DISCRETE || b == IREFC || has(kind, HASCOMPX)) return 2;
  return 4;
}

// The 12-byte header with HTK's sanity limits (ReadHTKHeader).
ParmHeader decode_header(const unsigned char* p, size_t size, bool big, const char* fname) {
  if (size < 12)
    raise(6313, strf("OpenParmChannel: cannot read HTK Header in File %s (%zu bytes)", fname,
                     size));
  ParmHeader h;
  h.n_samples = static_cast<int32_t>(bytes::get32(p, big));
  h.sample_period = static_cast<int32_t>(bytes::get32(p + 4, big));
  h.samp_size = static_cast<int16_t>(bytes::get16(p + 8, big));
  h.kind = bytes::get16(p + 10, big);
  if (h.samp_size <= 0 || h.samp_size > 5000 || h.n_samples <= 0 || h.sample_period <= 0 ||
      h.sample_period > 1000000)
    raise(6313, strf("OpenParmChannel: cannot read HTK Header in File %s (nSamples=%d "
                     "sampPeriod=%d sampSize=%d%s)",
                     fname, h.n_samples, h.sample_period, h.samp_size,
                     big ? "" : ", natural byte order"));
  return h;
}

}  // namespace

bool natural_read_order(const Config& cfg) { return order_flag(cfg, "NATURALREADORDER"); }
bool natural_write_order(const Config& cfg) { return order_flag(cfg, "NATURALWRITEORDER"); }

uint16_t parm_crc(const unsigned char* data, size_t n_words16, bool big_endian) {
  // HTK's crc = (crc * 65536 + word) % 36897, word by word; three words at a
  // time give the same remainder (crc < 2^16, so crc * 2^48 fits 64 bits).
  uint64_t crc = 0;
  size_t i = 0;
  for (; i + 3 <= n_words16; i += 3) {
    const uint64_t w = uint64_t(bytes::get16(data + 2 * i, big_endian)) << 32 |
                       uint64_t(bytes::get16(data + 2 * i + 2, big_endian)) << 16 |
                       bytes::get16(data + 2 * i + 4, big_endian);
    crc = ((crc << 48) + w) % 36897u;
  }
  for (; i < n_words16; ++i) crc = (crc * 65536u + bytes::get16(data + 2 * i, big_endian)) % 36897u;
  return static_cast<uint16_t>(crc);
}

ParmHeader read_parm_header(const std::string& file, const Config& cfg) {
  ExtName x = parse_extname(file);
  std::FILE* f = std::fopen(x.physical.c_str(), "rb");
  if (!f) raise(6310, "OpenParmChannel: cannot open Parm File " + x.logical);
  unsigned char buf[12];
  size_t n = std::fread(buf, 1, sizeof buf, f);
  std::fclose(f);
  const bool big = !natural_read_order(cfg) || bytes::host_is_big_endian();
  return decode_header(buf, n, big, x.logical.c_str());
}

void check_parm_header(const std::string& file, const Config& cfg, int open_code,
                       int header_code) {
  try {
    read_parm_header(file, cfg);
  } catch (HtkError& e) {
    const std::string name = parse_extname(file).logical;
    if (e.code() == 6310) raise(open_code, "IsWave: cannot open File " + name);
    throw e.wrap(header_code, "IsWave: cannot read HTK Header in File " + name);
  }
}

ParmKind target_kind(ParmKind src, const Config& cfg) {
  ParmKind tgt = ANON;
  if (auto s = cfg.get_string("HPARM", "TARGETKIND")) tgt = kind_from_string(*s);
  if (tgt == ANON)
    tgt = src & ~(HASCRCC | HASCOMPX);
  else if (base_kind(tgt) == ANON)
    tgt = (tgt & ~BASEMASK) | base_kind(src);
  if (base_kind(tgt) == IREFC) tgt = LPREFC | (tgt & ~BASEMASK);
  return tgt;
}

ParmSource read_parm_source(const std::string& file, const Config& cfg) {
  ExtName x = parse_extname(file);
  std::string format = to_upper(cfg.string_or("HPARM", "SOURCEFORMAT", "HTK"));
  if (format == "CSV") return import_csv(x, cfg);
  if (is_waveform_format(format)) return read_waveform_source(x, format, cfg);
  if (format != "HTK")
    raise(6270, "OpenParmChannel: Cannot read parameterised " + format + " data in " + x.logical);

  const std::string raw = read_whole(x.physical, x.logical);
  const auto* p = reinterpret_cast<const unsigned char*>(raw.data());
  const bool big = !natural_read_order(cfg) || bytes::host_is_big_endian();
  const char* fname = x.logical.c_str();
  ParmSource src;
  src.name = x.logical;
  ParmHeader& h = src.header;
  h = decode_header(p, raw.size(), big, fname);
  if (!valid_base_kind(h.kind))
    raise(6313, strf("OpenParmChannel: unknown parameter kind %d in HTK Header of File %s",
                     h.kind, fname));
  src.file_kind = h.kind;
  const ParmKind fk = h.kind;
  const bool is_wave = base_kind(fk) == WAVEFORM;
  if (is_wave) src.wave_period = h.sample_period;

  if (auto sk = cfg.get_string("HPARM", "SOURCEKIND")) {
    ParmKind want = kind_from_string(*sk);
    if (is_wave ? (want != ANON && want != WAVEFORM) : (want != ANON && want != fk))
      raise(6320, strf("OpenParmChannel: src file kind[%s] != IOConfig[%s] in File %s",
                       kind_to_string(fk).c_str(), kind_to_string(want).c_str(), fname));
  }

  const int cb = component_bytes(fk);
  if (h.samp_size % cb != 0 || (is_wave && h.samp_size != 2))
    raise(6313, strf("OpenParmChannel: sample size %d of kind %s is not a multiple of %d in "
                     "File %s",
                     h.samp_size, kind_to_string(fk).c_str(), cb, fname));
  const int dim = h.samp_size / cb;
  src.dim = dim;
  const bool crc = has(fk, HASCRCC) && !is_wave;
  const bool compx = has(fk, HASCOMPX) && !is_wave && base_kind(fk) != DISCRETE;
  const size_t body = size_t(h.n_samples) * size_t(h.samp_size);
  const size_t expect = 12 + body + (crc ? 2 : 0);
  if (raw.size() != expect)
    raise(6313, strf("OpenParmChannel: File %s has %zu bytes but its header gives %d samples "
                     "of %d bytes%s (%zu bytes)",
                     fname, raw.size(), h.n_samples, int(h.samp_size), crc ? " + CRC" : "",
                     expect));
  if (crc) {
    uint16_t stored = bytes::get16(p + 12 + body, big);
    uint16_t computed = parm_crc(p + 12, body / 2, big);
    if (stored != computed)
      raise(6350, strf("CloseBuffer: Crc error in File %s (stored %u, computed %u)", fname,
                       stored, computed));
  }

  // Decode all frames in one pass.
  const unsigned char* d = p + 12;
  long n = h.n_samples;
  Eigen::VectorXf A, B;
  if (compx) {
    if (n < 4)
      raise(6313, strf("OpenParmChannel: Can't read HTK COMPX vectors A and B in File %s",
                       fname));
    A.resize(dim);
    B.resize(dim);
    for (int j = 0; j < dim; ++j) A[j] = bytes::get_float(d + 4 * j, big);
    for (int j = 0; j < dim; ++j) B[j] = bytes::get_float(d + 4 * (dim + j), big);
    d += 8 * size_t(dim);
    n -= 4;
  } else if (base_kind(fk) == IREFC) {
    A = Eigen::VectorXf::Constant(dim, 32767.0f);
    B = Eigen::VectorXf::Zero(dim);
  }

  long first = 0;
  if (x.has_segment()) {
    long last = x.end < 0 ? n - 1 : x.end;
    if (x.start > last || last >= n)
      raise(6313, strf("OpenParmChannel: EXF segment [%ld,%ld] is not within file %s (%ld "
                       "samples)",
                       x.start, x.end, x.physical.c_str(), n));
    first = x.start;
    n = last - first + 1;
  }

  Observations& obs = src.obs;
  obs.sample_period = h.sample_period;
  obs.kind = fk & ~(HASCRCC | HASCOMPX);
  if (base_kind(fk) == IREFC) obs.kind = LPREFC | (obs.kind & ~BASEMASK);
  obs.data.resize(n, dim);
  float* out = obs.data.data();
  const unsigned char* q = d + size_t(first) * size_t(h.samp_size);
  const size_t count = size_t(n) * size_t(dim);
  if (cb == 4) {
    for (size_t i = 0; i < count; ++i) out[i] = bytes::get_float(q + 4 * i, big);
  } else if (A.size() > 0) {
    // HTK's decompression, in float: (s + B) / A.
    for (long r = 0; r < n; ++r)
      for (int j = 0; j < dim; ++j) {
        size_t i = size_t(r) * dim + j;
        float s = static_cast<int16_t>(bytes::get16(q + 2 * i, big));
        out[i] = (s + B[j]) / A[j];
      }
  } else {
    for (size_t i = 0; i < count; ++i)
      out[i] = static_cast<int16_t>(bytes::get16(q + 2 * i, big));
  }
  return src;
}

Observations source_table(const ParmSource& src, ParmKind tgt, const Config& cfg,
                          Reporter* rep, const FeatureXForm* xf) {
  if (base_kind(src.obs.kind) != WAVEFORM || base_kind(tgt) == WAVEFORM)
    return convert_table(src.obs, tgt, cfg, src.name, xf);
  return convert_table(code_waveform(src, tgt, cfg, rep), tgt, cfg, src.name, xf);
}

Observations source_observations(const ParmSource& src, ParmKind tgt, const Config& cfg,
                                 Reporter* rep, const FeatureXForm* xf) {
  return without_null_energy(source_table(src, tgt, cfg, rep, xf));
}

Observations read_observations(const std::string& file, const Config& cfg,
                               const FeatureXForm* xf) {
  ParmSource src = read_parm_source(file, cfg);
  ParmKind tgt = target_kind(src.file_kind, cfg);
  if (tgt == src.obs.kind && !xf) return std::move(src.obs);  // nothing to convert: no copy
  return source_observations(src, tgt, cfg, nullptr, xf);
}

Observations read_observations(const std::string& file, const Config& cfg, int code,
                               const char* function, const FeatureXForm* xf) {
  try {
    return read_observations(file, cfg, xf);
  } catch (HtkFatalError&) {
    throw;
  } catch (HtkError& e) {
    if (is_buffer_open_failure(e)) add_buffer_frames(e);
    e.wrap(code, strf("%s: Config parameters invalid", function));
    throw;
  }
}

}  // namespace ghtk
