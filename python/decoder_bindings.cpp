// Recognition of frames in memory against a word network (SLF), a
// dictionary and a model set: HVite's engine (network expansion, token
// passing, labels), so a file gives the labels HVite writes for it.
#include <string>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"
#include "lattice/decoder/decode_labels.h"
#include "lattice/decoder/decoder.h"
#include "lattice/decoder/model_catalog.h"
#include "lattice/network/network.h"
#include "python/bindings.h"

namespace ghtk::py {

namespace {

// What HVite holds for a network: the dictionary the network points into,
// the models as the decoder uses them (a copy of the set's parameters as
// they were when it was made), the expanded network and one decoder.
class Recogniser {
 public:
  Recogniser(const HmmSet& hs, const std::string& network, const std::string& dictionary,
             const DecoderOptions& opt, bool force_out, const Config& cfg)
      : dict_(Dictionary::load(dictionary)),
        models_(hs),
        net_(expand_network(read_slf(network), dict_, model_catalog(hs, models_, dict_),
                            NetworkOptions::from_config(cfg))),
        opt_(opt),
        force_out_(force_out),
        decoder_(net_, models_, opt_) {}
  Recogniser(const Recogniser&) = delete;  // the network points into dict_
  Recogniser& operator=(const Recogniser&) = delete;

  ParmKind kind() const { return models_.parm_kind(); }

  // The labels of the best path, as HVite writes them; HtkError 3231 for
  // another parameter kind than the models', 8571 for frames of the wrong
  // size, 8570 when no token reaches the network's end
  // (HVite then writes no labels).
  pb::list decode(const Observations& obs) {
    const ParmKind mask = static_cast<ParmKind>(~(HASCRCC | HASCOMPX));
    if ((obs.kind & mask) != (kind() & mask))
      raise(3231, strf("decode: incompatible sample kind %s vs %s",
                       kind_to_string(obs.kind & mask).c_str(),
                       kind_to_string(kind() & mask).c_str()));
    if (obs.dim() != models_.vec_size())
      raise(8571, strf("decode: data has %d values per frame but the models expect %d",
                       obs.dim(), models_.vec_size()));
    decoder_.start();
    for (int t = 0; t < obs.frames(); ++t) decoder_.process(obs.data.row(t).data());
    const DecodeResult res = decoder_.finish(force_out_);
    if (res.arcs.empty()) raise(8570, "decode: no token survived to the end of the network");
    LabelScoring sc;
    sc.lm_scale = opt_.lm_scale;
    sc.word_pen = opt_.word_pen;
    sc.pr_scale = opt_.pr_scale;
    sc.period = obs.sample_period;
    const Transcription labels = transcription_from_result(res, models_, sc);
    pb::list out;
    for (const Label& l : labels.first().labels)
      out.append(pb::make_tuple(l.start, l.end, l.name, l.score.value_or(0.0)));
    return out;
  }

 private:
  Dictionary dict_;
  DecoderModels models_;
  Network net_;
  DecoderOptions opt_;
  bool force_out_;
  Decoder decoder_;
};

}  // namespace

void bind_decoder(pb::module_& m) {
  pb::class_<Recogniser>(m, "Recogniser",
                         "HVite's recogniser for one word network (SLF) and dictionary.")
      .def(pb::init([](const HmmSet& hs, const std::string& network,
                       const std::string& dictionary, double beam, double word_beam,
                       int max_active, double lm_scale, double word_pen, double pr_scale,
                       const pb::object& config) {
             const Config cfg = make_config(config);
             DecoderOptions opt;
             opt.gen_beam = beam;
             opt.word_beam = word_beam;
             opt.max_active = max_active;
             opt.lm_scale = lm_scale;
             opt.word_pen = word_pen;
             opt.pr_scale = pr_scale;
             return new Recogniser(hs, network, dictionary, opt,
                                   cfg.bool_or("HREC", "FORCEOUT", false), cfg);
           }),
           pb::arg("hmmset"), pb::arg("network"), pb::arg("dictionary"),
           pb::arg("beam") = 1.0e10, pb::arg("word_beam") = 1.0e10, pb::arg("max_active") = 0,
           pb::arg("lm_scale") = 1.0, pb::arg("word_pen") = 0.0, pb::arg("pr_scale") = 1.0,
           pb::arg("config") = pb::none(),
           "HVite's -t, -v, -u, -s, -p, -r; config: HNET and HREC settings (as read_parm's)")
      .def("decode", &Recogniser::decode, pb::arg("parm"),
           "[(start, end, word, score), ...] of the best path, as HVite's label output")
      .def(
          "decode",
          [](Recogniser& r, const FrameArray& data, int64_t period) {
            return r.decode(observations_from(data, r.kind(), period));
          },
          pb::arg("data"), pb::arg("period"),
          "The same for frames x dim data with a sample period in 100 ns units.");
}

}  // namespace ghtk::py
