#include "tools/hcopy.h"

#include "htkio/base/error.h"
#include "htkio/base/ordered_parallel.h"
#include "htkio/base/progress.h"
#include "htkio/base/strings.h"
#include "htkio/parm/extname.h"
#include "htkio/parm/parm_vq.h"
#include "htkio/parm/waveform_source.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {
namespace {

// HCopy's ClampStEn: fixes start/end against the data length.
void clamp_times(double length, double& st, double& en, double margin) {
  st -= margin;
  if (st < 0) st = 0;
  if (en > 0.0) {
    en += margin;
  } else if (en < 0.0) {
    en = length + en + margin;
    if (en >= length) en = length;
    if (en < st) en = st;
    if (st > en) st = en;
  } else {
    en = length - margin;
  }
  if (en >= length) en = length;
  if (en < st) en = st;
  if (st > en) st = en;
}

Observations rows_of(const Observations& obs, long first, long n) {
  Observations o;
  o.kind = obs.kind;
  o.sample_period = obs.sample_period;
  o.data = obs.data.middleRows(first, n);
  return o;
}

// HCopy's ChopLabs: drops labels outside [start, end] (one sample of slack)
// and makes the rest relative to start.
void chop_labels(Transcription& t, double start, double end, double period) {
  for (auto& list : t.alternatives) {
    std::vector<Label> kept;
    for (auto& l : list.labels) {
      if (double(l.start) < start - period || (end > 0.0 && double(l.end) > end + period)) continue;
      l.start = static_cast<int64_t>(double(l.start) - start);
      l.end = static_cast<int64_t>(double(l.end) - start);
      kept.push_back(l);
    }
    list.labels = std::move(kept);
  }
}

bool has_level(const Label& l, int aux) {
  return aux == 0 || (size_t(aux) <= l.aux_names.size() && !l.aux_names[aux - 1].empty());
}

// HTK's AuxLabEndTime: a level-aux label spans up to the next label that
// has a name at that level.
int64_t level_end(const std::vector<Label>& ls, size_t i, int aux) {
  size_t p = i;
  while (aux != 0 && p + 1 < ls.size() && !has_level(ls[p + 1], aux)) ++p;
  return ls[p].end;
}

void check_level(const LabelList& ll, int aux, const char* fn) {
  if (aux > int(ll.max_aux()))
    raise(6570, strf("%s: aux idx %d > max[%zu]", fn, aux, ll.max_aux()));
}

}  // namespace

Observations chop_observations(const Observations& obs, double& start, double& end,
                               double margin, const std::string& name) {
  const bool wave = base_kind(obs.kind) == WAVEFORM;
  const double period = double(obs.sample_period);
  const double length = obs.frames() * period;
  // ChopWave tests the start before clamping, ChopParm after.
  if (wave && start >= length)
    raise(1030, strf("ChopWave: Source too short to get data from %.0f (%s)", start, name.c_str()));
  clamp_times(length, start, end, margin);
  if (!wave && start >= length)
    raise(1030,
          strf("ChopParm: Src file too short to get data from %.0f (%s)", start, name.c_str()));
  long st = static_cast<long>(start / period), en = static_cast<long>(end / period);
  if (en - st <= 0)
    raise(1030, strf("%s: Truncation options result in zero-length file (%s)",
                     wave ? "ChopWave" : "ChopParm", name.c_str()));
  return rows_of(obs, st, en - st);
}

Copier::Copier(const CopyOptions& opt, const Config& cfg, Reporter& rep)
    : opt_(opt), cfg_(cfg), rep_(rep), xform_(observation_xform(cfg)) {
  if (!opt_.source_format.empty()) cfg_.set("HPARM", "SOURCEFORMAT", opt_.source_format);
  codebook_ = load_tool_codebook(cfg_, 1000, "HCopy");
  save_as_vq_ = cfg_.bool_or("HCOPY", "SAVEASVQ", false);
  num_streams_ = int(cfg_.int_or("HCOPY", "NSTREAMS", 1));
  if (auto s = cfg_.get_string("HCOPY", "TARGETKIND")) {
    tgt_kind_ = kind_from_string(*s);
    if (has(tgt_kind_, HASNULLE))
      raise(1019, "SetConfParms: incompatible TARGETKIND=" + *s + " for coding");
  }
  if (tgt_kind_ == ANON)
    if (auto s = cfg_.get_string("HCOPY", "SOURCEKIND")) tgt_kind_ = kind_from_string(*s);
  if (opt_.times_set && (opt_.label_start > 0 || !opt_.label_name.empty()))
    raise(1019, "FixOptions: Specify -s/-e or -x but not both");
  if (opt_.label_start > 0 && !opt_.label_name.empty())
    raise(1019, "FixOptions: Specify label index or name but not both");
  if (opt_.labels) {
    label_opts_ = LabelOptions::from_config(cfg_);
    if (!opt_.out_label_format.empty())
      label_opts_.target_format = label_format_from_string(opt_.out_label_format);
    store_ = std::make_unique<LabelStore>();
    store_->set_options(label_opts_);
    for (const auto& m : opt_.mlfs) store_->add_mlf(m);
    if (!opt_.label_dir.empty()) store_->set_label_dir(opt_.label_dir);
    store_->set_label_ext(opt_.label_ext);
    if (!opt_.label_format.empty()) store_->set_format(opt_.label_format);
    if (!opt_.out_mlf.empty()) mlf_ = std::make_unique<MlfWriter>(opt_.out_mlf, label_opts_);
  }
}

Copier::~Copier() = default;

// The segment (start, end) a source's labels give (SetLabSeg), when they
// give it (-n, -x without -s/-e).
void Copier::label_segment(const Transcription& t, const std::string& src, double& start,
                           double& end, Reporter& rep) const {
  if (t.alternatives.empty()) raise(6570, "SetLabSeg: no labels for " + src);
  if (t.alternatives.size() > 1)
    rep.warning(1031, strf("SetLabSeg: label lists 2 to %zu will be ignored",
                           t.alternatives.size()));
  const LabelList& ll = t.alternatives[0];
  const auto& ls = ll.labels;
  const int aux = opt_.aux;
  if (aux > 0) check_level(ll, aux, opt_.label_name.empty() ? "GetAuxLabN" : "GetAuxCase");
  if (!opt_.label_name.empty()) {
    int k = 0;
    for (size_t i = 0; i < ls.size(); ++i) {
      const std::string& nm = aux == 0 ? ls[i].name
                              : size_t(aux) <= ls[i].aux_names.size() ? ls[i].aux_names[aux - 1]
                                                                       : std::string();
      if (nm == opt_.label_name && ++k == opt_.label_rep) {
        start = double(ls[i].start);
        end = double(level_end(ls, i, aux));
        return;
      }
    }
    raise(6571, strf("%s: %d case of %s nonexistent", aux ? "GetAuxCase" : "GetCase",
                     opt_.label_rep, opt_.label_name.c_str()));
  }
  std::vector<size_t> idx;  // labels present at the level
  for (size_t i = 0; i < ls.size(); ++i)
    if (has_level(ls[i], aux)) idx.push_back(i);
  const int nlabs = static_cast<int>(idx.size());
  int st = opt_.label_start < 0 ? nlabs + 1 + opt_.label_start : opt_.label_start;
  int en = opt_.label_end < 0 ? nlabs + 1 + opt_.label_end : opt_.label_end;
  if (st < 0 || st > nlabs)
    raise(1030, strf("FixLabIdxs: label start index [%d] out of range", st));
  if (en < st || st > nlabs)
    raise(1030, strf("FixLabIdxs: label end index  [%d] out of range", en));
  auto nth = [&](int n) {
    if (n < 1 || n > nlabs)
      raise(6571, aux ? strf("GetAuxLabN: %d'th aux[%d] label nonexistent", n, aux)
                      : strf("GetLabN: %d'th label nonexistent", n));
    return idx[n - 1];
  };
  start = double(ls[nth(st)].start);
  end = double(level_end(ls, nth(en), aux));
}

ParmSource Copier::read_source(const std::string& src, bool first) const {
  try {
    return read_parm_source(src, cfg_);
  } catch (HtkError& e) {
    if (!is_buffer_open_failure(e)) throw;
    // HTK's frames: HCopy's waveform copy (IsWave) or its coding buffer.
    if (tgt_kind_ == WAVEFORM || tgt_kind_ == ANON)
      throw e.wrap(1013, first ? "OpenWaveFile: OpenWaveInput failed"
                               : "AppendWave: OpenWaveInput failed");
    throw add_buffer_frames(e).wrap(1050, first ? "OpenParmFile: Config parameters invalid"
                                                : "AppendParm: Config parameters invalid");
  }
}

void Copier::open_source(CopyGroup& g, size_t i, double& offset, Reporter& rep) const {
  const std::string& src = g.sources[i];
  const bool first = i == 0;
  if (first && tgt_kind_ == ANON && opt_.source_format.empty())
    check_parm_header(src, cfg_, 1011, 1013);  // HCopy's IsWave
  Transcription cur;
  double start = opt_.start, end = opt_.end;
  if (opt_.labels) {
    cur = std::move(g.labels[i]);
    if (opt_.chop && !opt_.times_set)
      label_segment(cur, parse_extname(src).logical, start, end, rep);
  }
  ParmSource in = read_source(src, first);
  const bool file_wave = base_kind(in.file_kind) == WAVEFORM;
  const bool wave = first ? (tgt_kind_ == WAVEFORM || (tgt_kind_ == ANON && file_wave))
                          : tgt_kind_ == WAVEFORM;
  Observations obs;
  if (wave) {
    if (!file_wave)
      raise(6251, "OpenWaveInput: sample kind of " + in.name + " is not WAVEFORM");
    // Samples beyond 16 bits (libsndfile's formats) are rounded into range.
    obs = std::move(in.obs);
    obs.data = obs.data.array().round().max(-32768.0f).min(32767.0f);
  } else {
    obs = source_observations(in, target_kind(in.file_kind, cfg_), cfg_, &rep, xform_ptr(xform_));
  }
  if (!first) {
    if (obs.sample_period != g.out.sample_period)
      raise(1032, strf("%s: Input file %s has inconsistent sample rate",
                       wave ? "AppendWave" : "AppendParm", src.c_str()));
    if (base_kind(obs.kind) != base_kind(g.out.kind) || obs.dim() != g.out.dim())
      raise(1032, "AppendParm: Input file " + src + " has inconsistent tgt format");
  }
  if (opt_.chop) {
    obs = chop_observations(obs, start, end, opt_.margin, in.name);
    if (opt_.labels) chop_labels(cur, start, end, double(obs.sample_period));
  }
  if (opt_.trace & 2) {  // HCopy's T_KINDS trace
    const char* fmt = opt_.source_format.empty() ? "HTK" : opt_.source_format.c_str();
    if (first)
      rep.printf("Source file format: %s [%s]\nTarget file format: HTK [%s]\n"
                 "Source rate: %.0f Target rate: %.0f \n",
                 fmt, kind_to_string(in.file_kind).c_str(), kind_to_string(obs.kind).c_str(),
                 file_wave ? in.wave_period : double(in.header.sample_period),
                 double(obs.sample_period));
    else
      rep.printf("Appending file %s format: %s [%s]->[%s]\n", src.c_str(), fmt,
                 kind_to_string(in.file_kind).c_str(), kind_to_string(obs.kind).c_str());
  }
  const double len = obs.frames() * double(obs.sample_period);
  if (first) {
    g.out = std::move(obs);
  } else {
    FrameMatrix joined(g.out.frames() + obs.frames(), g.out.dim());
    joined << g.out.data, obs.data;
    g.out.data = std::move(joined);
  }
  if (!opt_.labels) return;
  if (first) {
    g.trans = std::move(cur);
    g.have_trans = true;
  } else {
    if (cur.alternatives.size() > g.trans.alternatives.size())
      raise(1031, "AppendLabs: lablist has no target to append to");
    for (size_t a = 0; a < cur.alternatives.size(); ++a)
      for (Label l : cur.alternatives[a].labels) {
        l.start = static_cast<int64_t>(double(l.start) + offset);
        l.end = static_cast<int64_t>(double(l.end) + offset);
        g.trans.alternatives[a].labels.push_back(l);
      }
  }
  offset += len;
}

void Copier::load_labels(CopyGroup& g) const {
  if (!opt_.labels) return;
  // Labels use the logical part of an extended name, as HTK; the label
  // store is searched in file order.
  for (const std::string& src : g.sources) g.labels.push_back(store_->load_for(parse_extname(src).logical));
}

// HTK's frame on a target that cannot be saved (a compressed value out of
// range is fatal at once, without it).
HtkError& Copier::save_error(HtkError& e, const CopyGroup& g) const {
  if (e.code() == 6393) return e;
  const bool wave = base_kind(g.out.kind) == WAVEFORM;
  return e.wrap(1014, strf("PutTargetFile: Could not save %s file %s", wave ? "waveform" : "parm",
                           g.target.c_str()));
}

// HCopy passes every frame through an observation of NSTREAMS streams:
// HParm quantises a _V target's (so a codebook that does not fit fails even
// when only the vectors are saved), SAVEASVQ keeps the symbols alone, and
// otherwise the vectors are saved in stream order (energies last when they
// form a stream of their own).
void Copier::observe(CopyGroup& g) const {
  const StreamLayout L = stream_widths(g.out.kind, g.out.dim(), num_streams_);
  const bool vq = has(g.out.kind, HASVQ);
  if (save_as_vq_ && !vq && base_kind(g.out.kind) != DISCRETE)
    raise(6373, "MakeObservation: No way to force discrete observation");
  if (vq) {
    Observations symbols = quantise_table(g.out, L, codebook_);
    if (save_as_vq_) {
      g.out = std::move(symbols);
      return;
    }
  }
  to_stream_order(g.out.data, g.out.kind, L.widths);
}

void Copier::make(CopyGroup& g) const {
  Reporter rep(rep_.tool(), &g.log, rep_.trace());
  double offset = 0.0;
  for (size_t i = 0; i < g.sources.size(); ++i) open_source(g, i, offset, rep);
  if (base_kind(g.out.kind) != WAVEFORM) observe(g);
  try {
    g.bytes = parm_file_bytes(g.target, g.out, cfg_);
  } catch (HtkError& e) {
    throw save_error(e, g);
  }
}

void Copier::save(CopyGroup& g) {
  rep_.print(g.log);
  try {
    write_parm_bytes(g.target, g.bytes);
  } catch (HtkError& e) {
    throw save_error(e, g);
  }
  if (opt_.trace & 1) {
    // HCopy's trace: the words of the group, wrapped after trace_width.
    std::vector<std::string> words;
    for (size_t i = 0; i < g.sources.size(); ++i) {
      if (i) words.push_back("+");
      words.push_back(parse_extname(g.sources[i]).logical);
    }
    words.push_back("->");
    words.push_back(g.target);
    std::string line;
    int len = 0;
    for (size_t i = 0; i < words.size(); ++i) {
      line += words[i] + " ";
      len += static_cast<int>(words[i].size()) + 1;
      if (len > opt_.trace_width && i + 1 < words.size()) {
        line += "\n    ";
        len = 0;
      }
    }
    if (len > 0) line += "\n";
    rep_.print(line);
  }
  if (g.have_trans) {
    std::string dir = opt_.out_label_dir.empty() ? dir_of(g.target) : opt_.out_label_dir;
    std::string lab = join_path(dir, strip_extension(base_name(g.target)));
    if (!opt_.label_ext.empty()) lab += "." + opt_.label_ext;
    if (g.trans.alternatives.empty() || g.trans.alternatives[0].labels.empty())
      rep_.warning(1031, "SaveLabs: No labels in transcription " + lab);
    if (mlf_)
      mlf_->add(lab, g.trans);
    else
      write_label_file(lab, g.trans, label_opts_);
  }
}

void Copier::copy(std::vector<CopyGroup> groups, int threads) {
  if (groups.empty()) return;
  // The first group fixes HCopy's target kind (its tgtPK: a waveform copy
  // or not) for the rest, so it runs alone; the rest run on `threads` and
  // are saved in order.
  auto fail = [&](CopyGroup& g) { rep_.print(g.log); };
  ProgressLine progress(rep_.tool(), static_cast<long>(groups.size()), {&rep_});
  auto save_done = [&](CopyGroup& g) {
    save(g);
    progress.file_done(g.out.frames());
  };
  CopyGroup& first = groups[0];
  try {
    load_labels(first);
    make(first);
  } catch (...) {
    fail(first);
    throw;
  }
  save_done(first);
  tgt_kind_ = first.out.kind;
  first = CopyGroup();
  run_in_order<CopyGroup>(
      groups.size() - 1, threads, [&](size_t i, CopyGroup& g) {
        g = std::move(groups[i + 1]);
        load_labels(g);
      },
      [&](int, CopyGroup& g) { make(g); }, save_done, fail);
}

void Copier::finish() {
  if (mlf_) with_frame(1014, "HCopy: Cannot write to MLF", [&] { mlf_->commit(); });
}

}  // namespace ghtk
