#include "tools/hvite_stream.h"

#include <memory>

#include <cmath>
#include <cstring>
#include <vector>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

StreamFormat stream_format_from_string(const std::string& s) {
  if (s == "htk") return StreamFormat::Htk;
  if (s == "text") return StreamFormat::Text;
  raise(3219, "HVite: stream format must be htk or text, not " + s);
}

namespace {
bool host_big_endian() {
  const uint16_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 0;
}
void swap4(unsigned char* p) {
  std::swap(p[0], p[3]);
  std::swap(p[1], p[2]);
}
}  // namespace

FrameReader::FrameReader(std::FILE* in, StreamFormat fmt, int dim, int64_t period,
                         bool natural_order)
    : in_(in), fmt_(fmt), dim_(dim), period_(period) {
  if (fmt_ != StreamFormat::Htk) return;
  unsigned char h[12];
  if (std::fread(h, 1, 12, in_) != 12) raise(6251, "FrameReader: stream too short for a header");
  // HTK files are big-endian unless NATURALREADORDER says otherwise.
  swap_ = natural_order ? false : !host_big_endian();
  auto get32 = [&](unsigned char* p) {
    if (swap_) swap4(p);
    int32_t v;
    std::memcpy(&v, p, 4);
    return v;
  };
  auto get16 = [&](unsigned char* p) {
    if (swap_) std::swap(p[0], p[1]);
    int16_t v;
    std::memcpy(&v, p, 2);
    return v;
  };
  get32(h);
  period_ = get32(h + 4);
  int size = get16(h + 8);
  ParmKind kind = static_cast<ParmKind>(get16(h + 10));
  if (has(kind, HASCOMPX) || base_kind(kind) == WAVEFORM)
    raise(6251, "FrameReader: stream data must be uncompressed float frames, not " +
                    kind_to_string(kind));
  if (size != 4 * dim_)
    raise(8571, strf("FrameReader: stream frames have %d values but the models expect %d",
                     size / 4, dim_));
}

bool FrameReader::next(float* frame) {
  if (fmt_ == StreamFormat::Htk) {
    size_t got = std::fread(frame, 4, dim_, in_);
    if (got < static_cast<size_t>(dim_)) return false;  // end (or a trailing checksum)
    if (swap_)
      for (int i = 0; i < dim_; ++i) swap4(reinterpret_cast<unsigned char*>(frame + i));
    return true;
  }
  for (;;) {
    buf_.clear();
    int c;
    while ((c = std::fgetc(in_)) != EOF && c != '\n') buf_.push_back(static_cast<char>(c));
    if (c == EOF && buf_.empty()) return false;
    ++line_;
    std::vector<std::string> words = split_ws(buf_);
    if (words.empty()) continue;
    if (static_cast<int>(words.size()) != dim_)
      raise(8571, strf("FrameReader: line %ld has %d values but the models expect %d", line_,
                       static_cast<int>(words.size()), dim_));
    for (int i = 0; i < dim_; ++i) {
      auto v = parse_double(words[i]);
      if (!v) raise(6250, strf("FrameReader: bad number %s on line %ld", words[i].c_str(), line_));
      frame[i] = static_cast<float>(*v);
    }
    return true;
  }
}

namespace {
void print_word(std::FILE* out, const std::string& word, int start, int end, double score,
                int64_t period) {
  std::fprintf(out, "%.0f %.0f %s %f\n", std::round(start * static_cast<double>(period)),
               std::round(end * static_cast<double>(period)), rewrite_string(word).c_str(),
               static_cast<float>(score));
  std::fflush(out);
}
}  // namespace

StreamStats run_stream(const Network& net, const DecoderModels& models, const DecoderOptions& opt,
                       FrameReader& in, std::FILE* out) {
  Decoder dec(net, models, opt);
  dec.start();
  std::vector<float> frame(models.vec_size());
  StreamStats st;
  int emitted = 0;  // word arcs already printed (the prefix of the final path)
  while (in.next(frame.data())) {
    dec.process(frame.data());
    ++st.frames;
    for (const FinalWord& w : dec.take_final_words()) {
      ++emitted;
      if (w.pron->output().empty()) continue;
      print_word(out, w.pron->output(), w.start_frame, w.end_frame,
                 w.score, in.period());
      ++st.words;
    }
  }
  DecodeResult res = dec.finish(true);
  st.survived = res.survived;
  int k = 0;
  for (const WordArc& a : res.arcs) {
    if (a.is_final || !a.pron) continue;
    if (k++ < emitted) continue;
    if (a.pron->output().empty()) continue;
    print_word(out, a.pron->output(), a.start_frame, a.end_frame,
               a.aclike + a.lmlike * opt.lm_scale + a.prlike * opt.pr_scale + opt.word_pen,
               in.period());
    ++st.words;
  }
  std::fprintf(out, ".\n");
  std::fflush(out);
  return st;
}

void recognise_stream(const HVite& hv, StreamFormat fmt, const std::string& input,
                      const Config& cfg) {
  if (!hv.network()) raise(3230, "HVite: streaming (-R) needs a network (-w file)");
  if (hv.options().n_toks > 1)
    raise(3230, "HVite: streaming (-R) gives the 1-best only, not with -n");
  if (hv.input_xform())
    raise(3230, "HVite: streaming (-R) does not apply the models' input transform");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(nullptr, std::fclose);
  if (input != "-") {
    file.reset(std::fopen(input.c_str(), "rb"));
    if (!file) raise(3210, "HVite: cannot open stream " + input);
  }
  FrameReader reader(file ? file.get() : stdin, fmt, hv.models().vec_size(),
                     cfg.int_or("", "TARGETRATE", 100000),
                     cfg.bool_or("", "NATURALREADORDER", false));
  run_stream(*hv.network(), hv.models(), hv.options().dec, reader, stdout);
}

}  // namespace ghtk
