// Writing HTK parameter files as HParm's SaveBuffer does.
#include <cmath>
#include <vector>

#include "htkio/base/byte_order.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"

namespace ghtk {
namespace {

// A waveform as HWave writes an HTK file: int16 samples, never compressed
// or checksummed.
std::string encode_wave(const Observations& obs, bool big) {
  if (obs.dim() != 1) raise(6352, strf("SaveBuffer: waveform with %d channels", obs.dim()));
  const long n = obs.frames();
  std::string out(12 + size_t(n) * 2, '\0');
  auto* p = reinterpret_cast<unsigned char*>(&out[0]);
  bytes::put32(p, uint32_t(n), big);
  bytes::put32(p + 4, uint32_t(obs.sample_period), big);
  bytes::put16(p + 8, 2, big);
  bytes::put16(p + 10, WAVEFORM, big);
  for (long i = 0; i < n; ++i) {
    long v = std::lround(obs.data(i, 0));
    if (v < -32768 || v > 32767) raise(6393, strf("SaveBuffer: sample %ld out of range", v));
    bytes::put16(p + 12 + 2 * i, uint16_t(int16_t(v)), big);
  }
  return out;
}

}  // namespace

std::string encode_parm_file(const Observations& obs, bool compressed, bool with_crc,
                             bool natural_order) {
  const bool big = !natural_order || bytes::host_is_big_endian();
  if (base_kind(obs.kind) == WAVEFORM) return encode_wave(obs, big);
  const int dim = obs.dim();
  const long frames = obs.frames();
  ParmKind kind = obs.kind & ~(HASNULLE | HASVQ);
  if (with_crc) kind |= HASCRCC;
  const bool discrete = base_kind(kind) == DISCRETE;
  const bool irefc = compressed && !discrete && base_kind(kind) == LPREFC;
  const bool compx = compressed && !discrete && !irefc;
  long n_samples = frames;
  int samp_size = dim * 4;
  if (discrete || compressed) samp_size = dim * 2;
  if (irefc) kind = IREFC | (kind & ~BASEMASK);
  if (compx) {
    kind |= HASCOMPX;
    n_samples += 4;  // the A and B vectors
  }
  if (samp_size > 5000 || samp_size <= 0)
    raise(6352, strf("SaveBuffer: sample size %d out of range", samp_size));

  std::string out(12 + size_t(n_samples) * samp_size + (with_crc ? 2 : 0), '\0');
  auto* p = reinterpret_cast<unsigned char*>(&out[0]);
  bytes::put32(p, uint32_t(n_samples), big);
  bytes::put32(p + 4, uint32_t(obs.sample_period), big);
  bytes::put16(p + 8, uint16_t(samp_size), big);
  bytes::put16(p + 10, kind, big);
  unsigned char* d = p + 12;
  const float* x = obs.data.data();
  const size_t count = size_t(frames) * dim;

  auto put_short = [&](size_t i, long v) {
    if (v < -32767 || v > 32767)
      raise(6393, strf("CompressPBlock: short out of range %ld", v));
    bytes::put16(d + 2 * i, uint16_t(int16_t(v)), big);
  };
  if (discrete) {
    for (size_t i = 0; i < count; ++i) put_short(i, std::lround(x[i]));
  } else if (compressed) {
    std::vector<float> A(dim), B(dim);
    if (irefc) {
      std::fill(A.begin(), A.end(), 32767.0f);
      std::fill(B.begin(), B.end(), 0.0f);
    } else {
      // CalcCompress: per-component range, A and B computed in double from
      // float differences, stored as float.
      for (int j = 0; j < dim; ++j) {
        float lo = frames > 0 ? obs.data(0, j) : 0.0f, hi = lo;
        for (long r = 0; r < frames; ++r) {
          float v = obs.data(r, j);
          if (v > hi) hi = v;
          if (v < lo) lo = v;
        }
        float range = hi - lo;
        if (range == 0.0f) {
          A[j] = 1.0f;
          B[j] = hi;
        } else {
          A[j] = static_cast<float>(2.0 * 32767.0 / range);
          B[j] = static_cast<float>(float(hi + lo) * 32767.0 / range);
        }
      }
      for (int j = 0; j < dim; ++j) bytes::put_float(d + 4 * j, A[j], big);
      for (int j = 0; j < dim; ++j) bytes::put_float(d + 4 * (dim + j), B[j], big);
      d += 8 * size_t(dim);
    }
    for (long r = 0; r < frames; ++r)
      for (int j = 0; j < dim; ++j) {
        size_t i = size_t(r) * dim + j;
        float v = x[i] * A[j] - B[j];
        double h = v < 0.0 ? double(v) - 0.5 : double(v) + 0.5;
        // HTK's (int) cast: NaN and values beyond int are INT_MIN on x86.
        const bool fits = h > -2147483649.0 && h < 2147483648.0;
        put_short(i, fits ? static_cast<long>(h) : -2147483648L);
      }
    d = p + 12;
  } else {
    for (size_t i = 0; i < count; ++i) bytes::put_float(d + 4 * i, x[i], big);
  }
  if (with_crc) {
    size_t body = size_t(n_samples) * samp_size;
    bytes::put16(p + 12 + body, parm_crc(p + 12, body / 2, big), big);
  }
  return out;
}

std::string parm_file_bytes(const std::string& file, const Observations& obs, const Config& cfg) {
  if (obs.frames() <= 0)
    raise(6352, "SaveBuffer: Cannot save empty buffer to file " + file);
  bool comp = cfg.bool_or("HPARM", "SAVECOMPRESSED", false);
  bool crc = cfg.bool_or("HPARM", "SAVEWITHCRC", true);
  return encode_parm_file(obs, comp, crc, natural_write_order(cfg));
}

void write_parm_bytes(const std::string& file, const std::string& bytes) {
  AtomicFile f(file, 6311, "SaveBuffer: cannot create file");
  f.write(bytes);
  f.commit();
}

void write_observations(const std::string& file, const Observations& obs, const Config& cfg) {
  write_parm_bytes(file, parm_file_bytes(file, obs, cfg));
}

}  // namespace ghtk
