// Live recognition of a frame stream (HVite -R): frames are read one at a
// time from a pipe, either as HTK parameter data (the 12-byte header, then
// uncompressed float frames, read until end of input whatever the header's
// sample count says) or as text rows (one frame per line, values separated
// by white space). Each recognised word is printed as soon as it is final,
// i.e. when every surviving token has it in its history (traceback
// convergence), as an HTK label line "start end word score"; at the end
// of the input the rest of the best hypothesis follows, then ".".
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

#include "htkio/base/config.h"
#include "lattice/decoder/decoder.h"
#include "tools/hvite.h"

namespace ghtk {

enum class StreamFormat { Htk, Text };
// "htk" or "text"; HtkError 3219 otherwise.
StreamFormat stream_format_from_string(const std::string& s);

// Reads frames of a fixed dimension from a stream without reading ahead.
class FrameReader {
 public:
  // For Htk input the header is read here. period is used for text input
  // (100 ns units). Throws HtkError on a bad header or a dimension that
  // does not match dim.
  FrameReader(std::FILE* in, StreamFormat fmt, int dim, int64_t period, bool natural_order);
  // Next frame into frame[0..dim-1]; false at end of input. Throws
  // HtkError for a malformed text row.
  bool next(float* frame);
  int64_t period() const { return period_; }

 private:
  std::FILE* in_;
  StreamFormat fmt_;
  int dim_;
  int64_t period_;
  bool swap_ = false;
  long line_ = 0;
  std::string buf_;
};

struct StreamStats {
  int frames = 0;
  int words = 0;
  bool survived = false;
};

// Decodes everything `in` holds and prints the words on out as they
// become final (flushed at once). Output stops at end of input.
StreamStats run_stream(const Network& net, const DecoderModels& models, const DecoderOptions& opt,
                       FrameReader& in, std::FILE* out);

// HVite -R: recognises the frames of `input` ("-" = standard input) with
// hv's network and models, the words on standard output. HtkError 3230
// without a network (-w file) or with -n, 3210 when input cannot be opened.
void recognise_stream(const HVite& hv, StreamFormat fmt, const std::string& input,
                      const Config& cfg);

}  // namespace ghtk
