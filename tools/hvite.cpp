#include "tools/hvite.h"

#include "hmmdefs/adapt/adapt_library.h"
#include "hmmdefs/adapt/apply_xform.h"
#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/ordered_parallel.h"
#include "htkio/base/progress.h"
#include "htkio/base/strings.h"
#include "htkio/dict/lattice_words.h"
#include "htkio/parm/parm.h"
#include "htkio/parm/parm_obs.h"
#include "htkio/slf/slf.h"
#include "lattice/decoder/decode_labels.h"
#include "lattice/decoder/model_catalog.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {

namespace {

// HTK's ReadLattice checks every word against the dictionary as it reads:
// its errors (8250 malformed SLF, 8251 unknown word) end in HVite's 3210
// frame, HTK's exit status.
Lattice read_word_net(const std::string& path, const Dictionary& dict,
                      const std::string& dict_file) {
  return with_frame(3210, "DoAlignment: ReadLattice failed", [&] {
    Lattice lat = read_slf(path);
    require_words_in_dict(lat, dict, path, dict_file);
    return lat;
  });
}

constexpr int T_TOP = 1;

ParmKind plain_kind(ParmKind k) { return k & ~(HASCRCC | HASCOMPX); }

// HTK's warnings about the network it built, in its order.
std::vector<std::pair<int, std::string>> network_warnings(const Network& net) {
  std::vector<std::pair<int, std::string>> w;
  if (net.duplicate_prons > 0)
    w.push_back({8221, strf("InitPronHolders: Total of %d duplicate pronunciations removed",
                            net.duplicate_prons)});
  for (const auto& [pron, word] : net.tee_words)
    w.push_back({8232, strf("ExpandWordNet: Pronunciation %d of %s is 'tee' word", pron,
                            word.c_str())});
  return w;
}

}  // namespace

std::string make_output_name(const std::string& file, const std::string& dir,
                             const std::string& ext) {
  std::string base = strip_extension(base_name(file));
  std::string name = ext.empty() ? base : base + "." + ext;
  return dir.empty() ? dir_of(file) + name : join_path(dir, name);
}

struct HVite::Impl {
  HmmSet hs;
  std::unique_ptr<DecoderModels> models;
  Dictionary dict;
  std::unique_ptr<Network> net;
  NetworkOptions net_opts;
  ModelCatalog catalog;  // the models the network expansion may use
  LabelStore labels;
  LabelOptions out_labels;
  // -k
  std::unique_ptr<AdaptLibrary> xforms;
  MeanStore means;
  const LinXForm* feature_xform = nullptr;  // CMLLR
  std::string speaker;
  std::optional<FeatureXForm> input_xform;  // the set's input transform, applied to every file read
};

HVite::HVite(const HViteOptions& opt, const Config& cfg, Reporter& rep)
    : opt_(opt), cfg_(cfg), rep_(rep), impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  // HTK loads the MLFs while reading its options, before the models.
  im.labels.set_options(LabelOptions::from_config(cfg));
  for (const auto& m : opt.mlfs) im.labels.add_mlf(m);
  if (!opt.lab_in_dir.empty()) im.labels.set_label_dir(opt.lab_in_dir);
  im.labels.set_label_ext(opt.lab_in_ext);
  if (!opt.lab_in_format.empty()) im.labels.set_format(opt.lab_in_format);
  const MmfConfig mcfg = MmfConfig::from_config(cfg);
  im.hs.allow_tee = true;  // HVite keeps tee (entry->exit) transitions
  load_tool_hmm_set(im.hs, {opt.mmfs, opt.hmm_list, opt.hmm_dir, opt.hmm_ext, &cfg}, mcfg, 3228, rep);
  im.input_xform = observation_xform(im.hs);
  im.models = std::make_unique<DecoderModels>(im.hs);
  if (opt.use_xform)
    im.xforms = std::make_unique<AdaptLibrary>(im.hs, [dirs = opt.xform_dirs](const std::string& n)
                                                          -> std::optional<MacroFile> {
      for (const std::string& d : dirs) {
        const std::string f = join_path(d, n);
        if (file_exists(f)) return MacroFile{f, read_file(f, 7010, "InitXFormScanner")};
      }
      return std::nullopt;
    });
  if (rep.tracing(T_TOP))
    rep.printf("Read %d physical / %d logical HMMs\n", im.hs.num_physical(), im.hs.num_logical());
  im.dict = with_frame(3213, "Main: ReadDict failed", [&] { return Dictionary::load(opt.dict_file); });
  im.net_opts = NetworkOptions::from_config(cfg);
  im.catalog = model_catalog(im.hs, *im.models, im.dict);
  im.out_labels = LabelOptions::from_config(cfg);
  if (!opt.lab_out_format.empty())
    im.out_labels.target_format = label_format_from_string(opt.lab_out_format);

  if (!opt.net_file.empty()) {
    if (!file_exists(opt.net_file))
      raise(3210, "DoRecognition: Cannot open Word Net file " + opt.net_file);
    Lattice lat = read_word_net(opt.net_file, im.dict, opt.dict_file);
    if (rep.tracing(T_TOP))
      rep.printf("Read lattice with %d nodes / %d arcs\n", static_cast<int>(lat.nodes.size()),
                 static_cast<int>(lat.links.size()));
    im.net = std::make_unique<Network>(
        expand_network(lat, im.dict, catalog(), im.net_opts));
    for (const auto& [code, text] : network_warnings(*im.net)) rep.warning(code, text);
    if (rep.tracing(T_TOP))
      rep.printf("Created network with %d nodes / %d links\n", im.net->num_nodes(),
                 im.net->num_links());
  }
}

HVite::~HVite() = default;

const DecoderModels& HVite::models() const { return *impl_->models; }
const Network* HVite::network() const { return impl_->net.get(); }
const Dictionary& HVite::dictionary() const { return impl_->dict; }

const ModelCatalog& HVite::catalog() const { return impl_->catalog; }

std::string HVite::make_label_name(const std::string& file) const {
  return make_output_name(file, opt_.lab_dir, opt_.lab_ext);
}

void HVite::process_into(const std::string& file, Workspace& ws, FileOutcome& out) const {
  const bool top = rep_.tracing(T_TOP);
  if (impl_->net) {
    if (top) out.log += strf("File: %s\n", file.c_str());
    const Observations obs = read_data(file);
    decode(file, obs, recognition_decoder(ws, opt_.dec.gen_beam), opt_.dec.gen_beam, false, out);
    return;
  }
  if (top) out.log += strf("Aligning File: %s\n", file.c_str());
  Lattice lat;
  if (opt_.net_per_file) {
    std::string lfn = make_output_name(file, opt_.lab_in_dir, opt_.lab_in_ext);
    lat = read_word_net(lfn, impl_->dict, opt_.dict_file);
    if (top)
      out.log += strf("Read lattice with %d nodes / %d arcs\n", static_cast<int>(lat.nodes.size()),
                      static_cast<int>(lat.links.size()));
  } else {
    Transcription t = impl_->labels.load_for(file);
    std::vector<std::string> words;
    if (!t.alternatives.empty())
      for (const Label& l : t.alternatives[0].labels) words.push_back(l.name);
    if (t.alternatives.empty() && opt_.boundary.empty())
      raise(3233, "DoAlignment: cannot align empty transcription");
    lat = lattice_from_words(words, opt_.boundary, impl_->dict);
    if (top)
      out.log += strf("Created lattice with %d nodes / %d arcs from label file\n",
                      static_cast<int>(lat.nodes.size()), static_cast<int>(lat.links.size()));
  }
  Network net =
      expand_network(lat, impl_->dict, catalog(), impl_->net_opts);
  for (const auto& [code, text] : network_warnings(net)) out.log += rep_.warning_line(code, text);
  const Observations obs = read_data(file);
  auto align = [&](double beam, bool restartable) {
    DecoderOptions dopt = opt_.dec;
    dopt.gen_beam = beam;
    Decoder dec(net, *impl_->models, dopt);
    return decode(file, obs, dec, beam, restartable, out);
  };
  if (opt_.beam_inc <= 0.0) {
    align(opt_.dec.gen_beam, false);
    return;
  }
  // -t beam inc limit: retry with wider beams until a token survives.
  double beam = opt_.dec.gen_beam;
  bool done = align(beam, true);
  beam += opt_.beam_inc;
  while (!done && beam <= opt_.beam_lim - opt_.beam_inc) {
    done = align(beam, true);
    beam += opt_.beam_inc;
  }
  if (!done) align(beam, false);
}

// A worker keeps its decoder of the recognition network while the beam
// stays the same, so its token slots and record pools are made once, not
// once per file.
Decoder& HVite::recognition_decoder(Workspace& ws, double beam) const {
  if (!ws.decoder || ws.beam != beam) {
    DecoderOptions dopt = opt_.dec;
    dopt.gen_beam = beam;
    ws.decoder = std::make_unique<Decoder>(*impl_->net, *impl_->models, dopt);
    ws.beam = beam;
  }
  return *ws.decoder;
}

const FeatureXForm* HVite::input_xform() const { return xform_ptr(impl_->input_xform); }

// The file's observations, checked against the models (HTK's ProcessFile).
Observations HVite::read_data(const std::string& file) const {
  const DecoderModels& m = *impl_->models;
  Observations obs = read_observations(file, cfg_, 3250, "ProcessFile", input_xform());
  if (plain_kind(obs.kind) != plain_kind(m.parm_kind()))
    raise(3231, strf("ProcessFile: Incompatible sample kind %s vs %s",
                     kind_to_string(plain_kind(obs.kind)).c_str(),
                     kind_to_string(plain_kind(m.parm_kind())).c_str()));
  if (obs.dim() != m.vec_size())
    raise(8571, strf("ProcessFile: data in %s has %d values per frame but the models expect %d",
                     file.c_str(), obs.dim(), m.vec_size()));
  to_stream_order(obs.data, obs.kind, m.swidth());
  if (const LinXForm* xf = impl_->feature_xform)
    for (int t = 0; t < obs.frames(); ++t) apply_lin_xform(*xf, obs.data.row(t).data(), obs.dim());
  return obs;
}

// HTK's UpdateSpkrStats for an input transform: a new speaker's transform
// is loaded and the models (or, for CMLLR, the observations) adapted.
void HVite::adapt_to(const std::string& file) {
  Impl& im = *impl_;
  std::string spkr;
  if (!mask_match(opt_.speaker_mask, file, &spkr))
    raise(999, "Input xform mask " + opt_.speaker_mask + " does not match filename " + file);
  if (spkr == im.speaker && im.models) return;
  im.speaker = spkr;
  const std::string name = opt_.xform_ext.empty() ? spkr : spkr + "." + opt_.xform_ext;
  const AdaptXFormPtr x = im.xforms->xform(name);
  im.feature_xform = shared_feature_xform(*x);
  im.means.apply(*x);
  im.models = std::make_unique<DecoderModels>(im.hs);
  if (im.feature_xform) im.models->set_log_det(static_cast<float>(0.5 * im.feature_xform->log_det));
}

// HTK's -T 1 line for a file: the best path's words and its scores.
std::string HVite::summary(const DecodeResult& res) const {
  std::string line;
  float aclk = 0.0f, lmlk = 0.0f;
  const DecoderOptions& d = opt_.dec;
  for (const WordArc& a : res.arcs) {
    if (!a.is_final) line += (a.pron ? a.pron->word : std::string("!NULL")) + " ";
    aclk += static_cast<float>(static_cast<float>(a.aclike) +
                               static_cast<float>(a.prlike) * d.pr_scale);
    lmlk += static_cast<float>(static_cast<float>(a.lmlike) * d.lm_scale + d.word_pen);
  }
  return line + strf(" ==  [%d frames] %.4f [Ac=%.1f LM=%.1f] (Act=%.1f)\n", res.frames,
                     (aclk + lmlk) / res.frames, aclk, lmlk,
                     static_cast<float>(res.total_active) / res.frames);
}

// The labels (1-best, or N-best from the lattice) and the lattice file.
void HVite::set_outputs(const std::string& file, const DecodeResult& res, int64_t period,
                        FileOutcome& out) const {
  const DecoderModels& m = *impl_->models;
  LabelScoring sc;
  sc.lm_scale = opt_.dec.lm_scale;
  sc.word_pen = opt_.dec.word_pen;
  sc.pr_scale = opt_.dec.pr_scale;
  sc.states = opt_.dec.states;
  sc.models = opt_.dec.models;
  sc.period = period;
  if (opt_.dec.n_toks > 1) {
    if (!opt_.lat_ext.empty()) {
      LatticeHeader head;
      head.utterance = file;
      head.lmname = opt_.net_file;
      head.vocab = opt_.dict_file;
      head.period = period;
      head.model_level = opt_.dec.models;
      out.lattice_text = format_hvite_lattice(res.lattice, m, opt_.lat_fields, head);
      out.lattice_name = make_output_name(file, opt_.lab_dir, opt_.lat_ext);
      out.has_lattice = true;
    }
    // With lattices written, HTK writes the best transcription only.
    const int n = opt_.lat_ext.empty() ? opt_.n_trans : 1;
    out.labels = Transcription();
    for (const auto& path : best_paths(res.lattice, n)) {
      DecodeResult one;
      one.arcs = path_arcs(res.lattice, path);
      Transcription t = transcription_from_result(one, m, sc);
      out.labels.alternatives.push_back(std::move(t.alternatives.front()));
    }
  } else {
    out.labels = transcription_from_result(res, m, sc);
  }
  if (opt_.has_lab_form) format_transcription(out.labels, opt_.lab_form, sc);
  out.has_labels = true;
  out.label_name = make_label_name(file);
}

bool HVite::decode(const std::string& file, const Observations& obs, Decoder& dec, double beam,
                   bool restartable, FileOutcome& out) const {
  const bool top = rep_.tracing(T_TOP);
  out.frames = obs.frames();
  dec.start();
  for (int t = 0; t < obs.frames(); ++t) dec.process(obs.data.row(t).data());
  DecodeResult res = dec.finish(opt_.force_out);
  if (res.frames == 0)
    out.warnings.push_back({-8570, "CompleteRecognition: No observations processed"});
  if (res.arcs.empty() && restartable) {
    if (top) out.log += strf("No tokens survived to final node of network at beam %.1f\n", beam);
    return false;
  }
  if (!res.survived && restartable) return false;
  if (res.arcs.empty()) {
    if (top) out.log += "No tokens survived to final node of network\n";
    out.warnings.push_back(
        {-8570, strf("ProcessFile: no token survived to the end of the network for %s, "
                     "no labels written", file.c_str())});
    return false;
  }
  if (!res.survived && top)
    out.log +=
        "No tokens survived to final node of network\n"
        "  Output most likely partial hypothesis within network\n";
  if (top) out.log += summary(res);
  set_outputs(file, res, obs.sample_period, out);
  return res.survived;
}

struct HVite::Outputs {
  Outputs(Reporter& rep, long files)
      : err_rep(rep.tool(), stderr), progress(rep.tool(), files, {&rep, &err_rep}) {}
  Reporter err_rep;
  ProgressLine progress;
  std::unique_ptr<MlfWriter> mlf;
  std::vector<std::pair<std::string, Transcription>> label_files;
};

void HVite::run(const std::vector<std::string>& files) {
  const bool top = rep_.tracing(T_TOP);
  if (!impl_->net && top) {
    rep_.print(opt_.net_per_file ? "New network will be used for each file\n"
                                 : "Label file will be used to align each file\n");
    rep_.flush();
  }
  Outputs outs(rep_, static_cast<long>(files.size()));
  if (!opt_.out_mlf.empty())
    outs.mlf = std::make_unique<MlfWriter>(opt_.out_mlf, impl_->out_labels);
  if (!opt_.use_xform) {
    run_files(files, outs);
  } else {  // one speaker's run of files at a time, each with its models
    for (size_t i = 0; i < files.size();) {
      adapt_to(files[i]);
      size_t j = i + 1;
      std::string s;
      while (j < files.size() && mask_match(opt_.speaker_mask, files[j], &s) &&
             s == impl_->speaker)
        ++j;
      run_files({files.begin() + i, files.begin() + j}, outs);
      i = j;
    }
  }
  if (outs.mlf) outs.mlf->commit();
  for (const auto& lf : outs.label_files) write_label_file(lf.first, lf.second, impl_->out_labels);
}

void HVite::run_files(const std::vector<std::string>& files, Outputs& outs) {
  std::vector<Workspace> spaces(worker_count(files.size(), opt_.threads));
  struct Item {
    const std::string* file = nullptr;
    FileOutcome out;
  };
  run_in_order<Item>(
      files.size(), opt_.threads, [&](size_t i, Item& it) { it.file = &files[i]; },
      [&](int w, Item& it) { process_into(*it.file, spaces[w], it.out); },
      [&](Item& it) {
        FileOutcome& o = it.out;
        rep_.print(o.log);
        rep_.flush();
        for (const auto& w : o.warnings) outs.err_rep.warning(w.first, w.second);
        outs.progress.file_done(o.frames);
        if (o.has_lattice) write_file_atomic(o.lattice_name, o.lattice_text, 3211);
        if (!o.has_labels) return;
        if (outs.mlf)
          outs.mlf->add(o.label_name, o.labels);
        else
          outs.label_files.emplace_back(o.label_name, std::move(o.labels));
      },
      [&](Item& it) {  // what the failing file logged before its error
        rep_.print(it.out.log);
        rep_.flush();
      });
}

}  // namespace ghtk
