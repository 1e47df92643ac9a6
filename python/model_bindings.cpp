// Model sets: loading and saving MMFs (text and binary), their parameters
// as numpy arrays, and per-state log-likelihoods of frames as HVite
// computes them.
#include <memory>
#include <string>
#include <vector>

#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "lattice/decoder/decoder_models.h"
#include "python/bindings.h"
#include "python/model_access.h"

namespace ghtk::py {

namespace {

std::vector<std::string> paths_of(const pb::object& files) {
  if (pb::isinstance<pb::str>(files)) return {files.cast<std::string>()};
  return files.cast<std::vector<std::string>>();
}

// HTK's LoadHMMSet over -H files and an HMM list (a file, or the names).
// Tee models are kept, as HVite keeps them.
std::unique_ptr<HmmSet> load_models(const pb::object& mmfs, const pb::object& hmm_list,
                                    const pb::object& config) {
  auto hs = std::make_unique<HmmSet>();
  hs->allow_tee = true;
  for (const std::string& f : paths_of(mmfs)) add_mmf(*hs, f);
  if (pb::isinstance<pb::str>(hmm_list))
    make_hmm_set(*hs, hmm_list.cast<std::string>());
  else
    for (const std::string& name : hmm_list.cast<std::vector<std::string>>())
      hs->add_hmm(name, name);
  load_hmm_set(*hs, "", "", MmfConfig::from_config(make_config(config)));
  return hs;
}

// HHEd -w: the whole set into one MMF, gConsts computed afresh as HHEd
// does before it saves.
void save_models(HmmSet& hs, const std::string& path, bool binary) {
  fix_all_gconsts(hs);
  save_in_one_file(hs, path);
  save_hmm_set(hs, "", "", "", binary, MmfConfig{});
}

pb::array_t<float> vector_array(const std::vector<float>& v) {
  pb::array_t<float> a(static_cast<pb::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// Copies values into a parameter vector of the same size (ValueError
// otherwise).
void assign(ParamVec& p, const pb::array_t<float, pb::array::c_style | pb::array::forcecast>& v,
            const char* what) {
  if (v.ndim() != 1 || v.shape(0) != p.size())
    throw pb::value_error(strf("%s must have %d values", what, p.size()));
  std::copy(v.data(), v.data() + p.size(), p.v.begin());
}

pb::array_t<double> transitions(const HmmSet& hs, const std::string& model) {
  const TransMat& t = *find_model(hs, model).trans;
  pb::array_t<double> a({t.n, t.n});
  auto r = a.mutable_unchecked<2>();
  for (int i = 0; i < t.n; ++i)
    for (int j = 0; j < t.n; ++j) r(i, j) = t.prob(i, j);
  return a;
}

void set_transitions(HmmSet& hs, const std::string& model,
                     const pb::array_t<double, pb::array::c_style | pb::array::forcecast>& p) {
  TransMat& t = *find_model(hs, model).trans;
  if (p.ndim() != 2 || p.shape(0) != t.n || p.shape(1) != t.n)
    throw pb::value_error(strf("transitions must be %d x %d", t.n, t.n));
  auto r = p.unchecked<2>();
  for (int i = 0; i < t.n; ++i)
    for (int j = 0; j < t.n; ++j) t.set_prob(i, j, r(i, j));
}

// The variance vector of a diagonal Gaussian; HtkError 7020 for another
// covariance kind.
ParamVec& diagonal_variance(HmmSet& hs, const std::string& model, int state, int mixture,
                            int stream) {
  MixPdf& mp = find_mixture(hs, model, state, stream, mixture);
  if (mp.ckind != CovKind::Diag)
    raise(7020, strf("variance: %s state %d mixture %d has a %s covariance, not DIAGC",
                     model.c_str(), state, mixture, cov_kind_name(mp.ckind)));
  return *mp.var;
}

pb::array_t<float> variance(HmmSet& hs, const std::string& model, int state, int mixture,
                            int stream) {
  return vector_array(diagonal_variance(hs, model, state, mixture, stream).v);
}

void set_variance(HmmSet& hs, const std::string& model, int state, int mixture, int stream,
                  const pb::array_t<float, pb::array::c_style | pb::array::forcecast>& v) {
  ParamVec& var = diagonal_variance(hs, model, state, mixture, stream);
  for (pb::ssize_t i = 0; i < v.size(); ++i)
    if (!(v.data()[i] > 0.0f)) throw pb::value_error("variances must be positive");
  assign(var, v, "variance");
  fix_all_gconsts(hs);  // a shared variance vector changes every Gaussian using it
}

// log b_j(x) of each emitting state j (column j-2) of `model` for each
// frame: the decoder's evaluation (HTK's, bit for bit, for single-stream
// diagonal sets).
pb::array_t<float> state_log_likelihoods(const HmmSet& hs, const FrameArray& data,
                                         const std::string& model) {
  const HmmDef& h = find_model(hs, model);
  const Observations obs = observations_from(data, hs.opts.parm_kind, 0);
  if (obs.dim() != hs.opts.vec_size)
    raise(8571, strf("state_log_likelihoods: data has %d values per frame but the models "
                     "expect %d", obs.dim(), hs.opts.vec_size));
  const DecoderModels models(hs);
  LikelihoodCache cache = models.make_cache();
  pb::array_t<float> out({obs.frames(), h.num_emitting()});
  auto r = out.mutable_unchecked<2>();
  for (int t = 0; t < obs.frames(); ++t)
    for (int j = 0; j < h.num_emitting(); ++j)
      r(t, j) = models.state_log_prob(h.state(j + 1).index, obs.data.row(t).data(), t, cache);
  return out;
}

}  // namespace

void bind_models(pb::module_& m) {
  pb::class_<HmmSet>(m, "HmmSet",
                     "An HMM set. Models by logical name; states numbered as in MMFs "
                     "(2..N-1 emitting), streams and mixtures from 1.")
      .def_property_readonly("names", &HmmSet::logical_names, "logical model names, list order")
      .def_property_readonly("physical_names",
                             [](const HmmSet& hs) {
                               std::vector<std::string> names;
                               for (const HmmDef* h : hs.physical_hmms()) names.push_back(h->name);
                               return names;
                             })
      .def_property_readonly("vec_size", [](const HmmSet& hs) { return hs.opts.vec_size; })
      .def_property_readonly("parm_kind",
                             [](const HmmSet& hs) { return kind_to_string(hs.opts.parm_kind); })
      .def("num_states", [](const HmmSet& hs, const std::string& model) {
             return find_model(hs, model).num_states;
           }, pb::arg("model"), "N, entry and exit states included")
      .def("num_mixtures", [](HmmSet& hs, const std::string& model, int state, int stream) {
             return find_stream(hs, model, state, stream).num_mix();
           }, pb::arg("model"), pb::arg("state"), pb::arg("stream") = 1)
      .def("transitions", &transitions, pb::arg("model"), "N x N transition probabilities")
      .def("set_transitions", &set_transitions, pb::arg("model"), pb::arg("probabilities"))
      .def("weights", [](HmmSet& hs, const std::string& model, int state, int stream) {
             std::vector<float> w;
             for (const MixtureElem& me : find_stream(hs, model, state, stream).mix)
               w.push_back(me.weight);
             return vector_array(w);
           }, pb::arg("model"), pb::arg("state"), pb::arg("stream") = 1, "mixture weights")
      .def("mean", [](HmmSet& hs, const std::string& model, int state, int mixture, int stream) {
             return vector_array(find_mixture(hs, model, state, stream, mixture).mean->v);
           }, pb::arg("model"), pb::arg("state"), pb::arg("mixture") = 1, pb::arg("stream") = 1)
      .def("set_mean", [](HmmSet& hs, const std::string& model, int state, int mixture, int stream,
                          const pb::array_t<float, pb::array::c_style | pb::array::forcecast>& v) {
             assign(*find_mixture(hs, model, state, stream, mixture).mean, v, "mean");
           }, pb::arg("model"), pb::arg("state"), pb::arg("mixture"), pb::arg("stream"),
           pb::arg("values"))
      .def("variance", &variance, pb::arg("model"), pb::arg("state"), pb::arg("mixture") = 1,
           pb::arg("stream") = 1, "diagonal variances")
      .def("set_variance", &set_variance, pb::arg("model"), pb::arg("state"), pb::arg("mixture"),
           pb::arg("stream"), pb::arg("values"), "sets variances and refreshes the gConsts")
      .def("state_log_likelihoods", &state_log_likelihoods, pb::arg("data"), pb::arg("model"),
           "frames x (N-2) log output probabilities of the model's emitting states")
      .def("save", &save_models, pb::arg("path"), pb::arg("binary") = false,
           "Writes the whole set into one MMF (text or binary), as HHEd -w does")
      .def("save_list", [](const HmmSet& hs, const std::string& path) { save_hmm_list(hs, path); },
           pb::arg("path"), "Writes the HMM list");

  m.def("load_mmf", &load_models, pb::arg("mmfs"), pb::arg("hmm_list"),
        pb::arg("config") = pb::none(),
        "Loads MMFs (a path or a list of paths, as -H) for the models of an HMM list (a file, "
        "or a list of names).");
}

}  // namespace ghtk::py
