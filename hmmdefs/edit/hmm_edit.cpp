#include "hmmdefs/edit/hmm_edit.h"

#include <cctype>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/edit/full_covariance.h"
#include "hmmdefs/edit/mixture_split.h"
#include "hmmdefs/edit/stream_split.h"
#include "hmmdefs/edit/tying.h"
#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/mmf/mmf_parser.h"
#include "hmmdefs/model/itemlist.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

void HmmEditor::skip_space() {
  while (pos_ < text_->size() && std::isspace(static_cast<unsigned char>((*text_)[pos_]))) ++pos_;
}

std::string HmmEditor::read_string(const char* what) {
  skip_space();
  std::optional<std::string> s = parse_string(*text_, pos_);
  if (!s) raise(2650, strf("ChkedAlpha: String read error - %s", what));
  return *s;
}

int HmmEditor::read_int(const char* what, int lo, int hi) {
  skip_space();
  const size_t start = pos_;
  while (pos_ < text_->size() && !std::isspace(static_cast<unsigned char>((*text_)[pos_]))) ++pos_;
  auto v = parse_long(text_->substr(start, pos_ - start));
  if (!v) raise(2650, strf("ChkedInt: Integer read error - %s", what));
  if (*v < lo || *v > hi) raise(2651, strf("ChkedInt: Integer out of range - %s", what));
  return static_cast<int>(*v);
}

double HmmEditor::read_float(const char* what, double lo, double hi) {
  skip_space();
  const size_t start = pos_;
  while (pos_ < text_->size() && !std::isspace(static_cast<unsigned char>((*text_)[pos_]))) ++pos_;
  auto v = parse_double(text_->substr(start, pos_ - start));
  if (!v) raise(2650, strf("ChkedFloat: Float read error - %s", what));
  if (*v < lo || *v > hi) raise(2651, strf("ChkedFloat: Float out of range - %s", what));
  return *v;
}

HmmEditor::HmmEditor(HmmSet& hs, Reporter& rep, bool use_leaf_stats)
    : hs_(hs), rep_(rep), use_leaf_stats_(use_leaf_stats), cmd_trace_(rep.trace()) {
  settings_.use_leaf_stats = use_leaf_stats;
}

HmmEditor::HmmEditor(HmmSet& hs, Reporter& rep, const EditSettings& settings)
    : HmmEditor(hs, rep, settings.use_leaf_stats) {
  settings_ = settings;
}

void HmmEditor::run_script(const std::string& text, const std::string& name) {
  text_ = &text;
  pos_ = 0;
  // HTK's DoEdit: a TR level holds for the next command (and its
  // repetitions, with SH and ST in between); then the -T level is back.
  std::string last, prev;
  for (;;) {
    skip_space();
    if (pos_ + 2 > text.size()) break;
    const std::string cmd = text.substr(pos_, 2);
    pos_ += 2;
    if (pos_ < text.size() && !std::isspace(static_cast<unsigned char>(text[pos_])))
      raise(2650, strf("DoEdit: White space expected after command %s", cmd.c_str()));
    if ((cmd != last && prev != "TR" && cmd != "SH" && cmd != "ST") || cmd == "TR")
      rep_.set_trace(cmd_trace_);
    run_command(cmd, last, name);
    if (cmd != "TR" && cmd != "SH" && cmd != "ST") last = cmd;
    prev = cmd;
  }
  text_ = nullptr;
}

void HmmEditor::run_command(const std::string& cmd, const std::string& last, const std::string& name) {
  if (cmd == "AT") edit_trans(true);
  else if (cmd == "RT") edit_trans(false);
  else if (cmd == "MU") mix_up();
  else if (cmd == "TI") tie();
  else if (cmd == "UT") untie();
  else if (cmd == "MM") make_macros();
  else if (cmd == "SS") split(false);
  else if (cmd == "SU") split(true);
  else if (cmd == "SW") stream_width();
  else if (cmd == "UF") use_file();
  else if (cmd == "RM") remove_means();
  else if (cmd == "FC") to_full_covariance(hs_);  // HTK prints nothing
  else if (cmd == "SK") {
    const std::string k = read_string("SK sample kind");
    if (rep_.tracing(T_BID))
      rep_.printf("\nSK %s\n Set parameter kind of currently loaded HMM set\n", k.c_str());
    hs_.opts.parm_kind = kind_from_string(k);
  }
  else if (cmd == "CO") compact();
  else if (cmd == "CL") clone();
  else if (cmd == "LS") load_stats(read_string("LS stats file name"), true);
  else if (cmd == "RO") outliers();
  else if (cmd == "QS") question();
  else if (cmd == "TB") tree_build(last == "TB");
  else if (cmd == "TC") cluster(false);
  else if (cmd == "NC") cluster(true);
  else if (cmd == "ST") show_trees();
  else if (cmd == "LT") load_trees();
  else if (cmd == "AU") add_unseen();
  else if (cmd == "TR") set_trace();
  else if (cmd == "SH") show();
  else if (cmd == "RN") hs_.opts.hmm_set_id = read_string("RN Rename the HMM Set identifier");
  else if (cmd == "JO") join_size();
  else if (cmd == "HK") set_hset_kind();
  else if (cmd == "MD") mix_down_cmd();
  else if (cmd == "PS") power_size_cmd();
  else if (cmd == "FA") floor_average();
  else if (cmd == "FV") floor_vector();
  else if (cmd == "RC") regression_classes();
  else if (cmd == "RP") reorder_features();
  else if (cmd == "PR") project();
  else if (cmd == "DP") duplicate();
  else if (cmd == "MT") make_triphones();
  else if (cmd == "XF") set_input_xform();
  else raise(2650, strf("DoEdit: Command %s not recognised (in %s)", cmd.c_str(), name.c_str()));
}

// XF: HTK's InputXFormCommand. The macro is named after the file (path
// dropped, extension kept); a set that has that ~j macro already keeps it
// and the file is not read. A missing file is HTK's "Failed to find".
void HmmEditor::set_input_xform() {
  const std::string fn = read_string("XF input Xform file name");
  if (rep_.tracing(T_BID)) rep_.printf("\nXF %s\n Setting HMMSet input XForm\n", fn.c_str());
  const std::string name = base_name(fn);
  InputXFormPtr xf = hs_.find_input_xform(name);
  if (!xf) {
    std::string text;
    try {
      text = read_file(fn, 5010, "InitSource");
    } catch (HtkError&) {
      raise_fatal(7035, "Failed to find macroname " + name);
    }
    MmfSource src(fn, std::move(text), false);
    xf = MmfParser(hs_, src, &rep_).load_xform_file(name);
  }
  ++xf->nuse;
  hs_.input_xform = xf;
}

// AT/RT: HTK's EditTransMat, in single precision as HTK.
void HmmEditor::edit_trans(bool adding) {
  int max_states = 0;
  for (const HmmDef* h : hs_.physical_hmms()) max_states = std::max(max_states, h->num_states);
  const int i = read_int("From state", 1, max_states - 1);
  const int j = read_int("To state", 2, max_states);
  const float prob = adding ? static_cast<float>(read_float("AT transition prob", 0.0, 0.999999)) : 0.0f;
  if (rep_.tracing(T_BID)) {
    if (adding) rep_.printf("\nAT %d %d %.3f {}\n Adding transitions to transP\n", i, j, prob);
    else rep_.printf("\nRT %d %d {}\n Removing transitions from transP\n", i, j);
  }
  ItemList l = parse_item_list(*text_, pos_, hs_, 't');
  if (l.empty()) {
    rep_.warning(2631, "EditTransMat: No trans mats to edit!");
    return;
  }
  std::unordered_set<const TransMat*> seen;
  int nedit = 0;
  for (const Item& it : l.items) {
    TransMat& tm = *it.hmm->trans;
    if (!seen.insert(&tm).second) continue;
    const int N = it.hmm->num_states;
    if (i < 1 || i > N - 1 || j < 2 || j > N)
      raise(2632, strf("EditTransMat: States (%d->%d) out of range for %s", i, j,
                       it.hmm->name.c_str()));
    float* row = &tm.logp[(i - 1) * N];
    row[j - 1] = prob;
    float sum = 0.0f;
    for (int k = 1; k <= N; ++k)
      if (k != j) {
        const float x = row[k - 1];
        row[k - 1] = x < LSMALL ? 0.0f : static_cast<float>(std::exp(x));
        sum += row[k - 1];
      }
    sum /= 1.0f - row[j - 1];
    for (int k = 1; k <= N; ++k) {
      float x = row[k - 1];
      if (k != j) x /= sum;
      row[k - 1] = x < MINLARG ? static_cast<float>(LZERO) : static_cast<float>(std::log(x));
    }
    ++nedit;
  }
  if (rep_.tracing(T_BID)) rep_.printf(" %cT: %d transP matrices adjusted\n", adding ? 'A' : 'R', nedit);
}

// MU [+]n {items}: the arguments, then mixture_split does the work.
void HmmEditor::mix_up() {
  skip_space();
  int trg;
  if (pos_ < text_->size() && (*text_)[pos_] == '+') {
    ++pos_;
    trg = -read_int("Mix increment", 1, 1 << 30);
  } else {
    trg = read_int("Mix target", 1, 1 << 30);
  }
  if (rep_.tracing(T_BID)) {
    if (trg > 0) rep_.printf("\nMU %d {}\n Mixup to %d components per stream\n", trg, trg);
    else rep_.printf("\nMU +%d {}\n Mixup by %d components per stream\n", -trg, -trg);
  }
  ItemList l = parse_item_list(*text_, pos_, hs_, 'p');
  if (l.empty()) {
    rep_.warning(2631, "MixUpCommand: No mixtures to increase!");
    return;
  }
  gc_threshold_ = ghtk::mix_up(hs_, l, trg, rep_);
  // HTK clears the split counts (hooks) of the Gaussians MU touched.
  for (const Item& it : l.items)
    for (const MixtureElem& me : it.stream_elem().mix) split_counts_.n.erase(me.pdf.get());
}

// TI macro {items}: the arguments, then tying does the work.
void HmmEditor::tie() {
  const std::string name = read_string("TI macro name");
  if (name.size() > 20) rep_.warning(2639, strf("TieCommand: %s is rather long for a macro name!", name.c_str()));
  ItemList l = parse_item_list(*text_, pos_, hs_, ' ');
  if (rep_.tracing(T_BID | T_MAC)) rep_.printf("\nTI %s {}\n Tie items\n", name.c_str());
  if (l.empty()) {
    rep_.warning(2631, strf("ApplyTie: Macro %s has nothing to tie of type %c", name.c_str(), l.type));
    return;
  }
  if (l.type == 'p') tie_pdfs(hs_, l, name, join_, rep_);
  else tie_items(hs_, l, name, rep_);
}

// UT {items}.
void HmmEditor::untie() {
  if (rep_.tracing(T_BID | T_MAC)) rep_.print("\nUT {}\n Untie previously tied structures\n");
  ItemList l = parse_item_list(*text_, pos_, hs_, ' ');
  if (l.empty()) {
    rep_.warning(2631, "UntieCommand: No items to untie");
    return;
  }
  untie_items(hs_, l, rep_);
}

// MM name {items}: HTK's MakeIntoMacrosCommand: each item not yet a macro
// becomes macro name1, name2, ...
void HmmEditor::make_macros() {
  const std::string mac = read_string("MM macro name");
  if (rep_.tracing(T_BID | T_MAC)) rep_.printf("\nMM %s {}\n Make each item into macro\n", mac.c_str());
  if (mac.size() > 20)
    rep_.warning(2639, strf("MakeIntoMacrosCommand: %s is rather long for a macro name!", mac.c_str()));
  ItemList l = parse_item_list(*text_, pos_, hs_, ' ');
  if (l.type == 'p' || l.type == 'h')
    raise(2640, "MakeIntoMacros: Cannot convert PDFs or HMMs into macro");
  int n = 0;
  for (const Item& it : l.items) {
    std::string* macro = nullptr;
    switch (l.type) {
      case 's': macro = &it.state_info().macro; break;
      case 'm': macro = &it.mix_elem().pdf->macro; break;
      case 'u': macro = &it.mix_elem().pdf->mean->macro; break;
      case 'v': macro = &it.mix_elem().pdf->var->macro; break;
      case 't': macro = &it.hmm->trans->macro; break;
      default: raise(7399, strf("MakeIntoMacros: items of type %c are not supported", l.type));
    }
    if (!macro->empty()) continue;
    ItemList one;
    one.type = l.type;
    one.items.push_back(it);
    tie_items(hs_, one, mac + std::to_string(++n), rep_);
  }
  if (rep_.tracing(T_BID))
    rep_.printf(" MM: Made %d ~%c macros for %d items\n", n, l.type, static_cast<int>(l.items.size()));
}

// SS n / SU n w1 .. wn: HTK's SplitStreamCommand.
void HmmEditor::split(bool user_widths) {
  const int S = read_int("No. streams", 2, 4);
  std::vector<int> widths;
  if (user_widths)
    for (int s = 0; s < S; ++s) widths.push_back(read_int("Stream width", 1, hs_.opts.vec_size));
  if (rep_.tracing(T_BID | T_MAC | 0x80)) {
    if (user_widths) {
      rep_.printf("\nSU %d", S);
      for (int w : widths) rep_.printf(" %d", w);
      rep_.print("\n splitting into user defined stream widths\n");
    } else {
      rep_.printf("SS %d\n splitting into standard stream widths\n", S);
    }
  }
  bool simple = true;
  if (!user_widths) {
    if (hs_.opts.num_streams() != 1) raise(2640, "SplitStreamCommand: Cannot split multiple streams");
    widths = standard_stream_widths(hs_, S, &simple);
    if (rep_.tracing(T_BID | 0x80)) {
      rep_.printf(" Calculated %d stream widths: ", S);
      for (int w : widths) rep_.printf(" %d", w);
      rep_.print("\n");
    }
  }
  const int n = split_streams(hs_, widths, simple, rep_);
  if (rep_.tracing(T_BID | 0x80))
    rep_.printf(" S%c: %d state's stream widths adjusted\n", user_widths ? 'U' : 'S', n);
}

// UF file: HTK's UseCommand: new macros go to MMF `file`, saved with the set.
void HmmEditor::use_file() {
  const std::string fn = read_string("UF file name");
  if (rep_.tracing(T_BID)) rep_.printf("\nUF %s\n Using MMF file to store new macros", fn.c_str());
  hs_.edit_fidx = add_mmf(hs_, fn);
  hs_.mmfs[hs_.edit_fidx - 1].loaded = true;
}

// RM file: HTK's RemMeansCommand: the mean of the first state and mixture
// of the model in `file` is subtracted from every Gaussian's mean (once per
// Gaussian, so a mean two Gaussians share loses it twice, as in HTK).
void HmmEditor::remove_means() {
  const std::string fn = read_string("RM hmm file name");
  if (rep_.tracing(T_BID)) rep_.printf("\nRM %s\n Subracting HMM Mean from HMMSet means\n", fn.c_str());
  HmmSet one;
  try {
    make_one_hmm(one, fn);
    load_hmm_set(one, "", "", MmfConfig{}, nullptr);
  } catch (HtkError& e) {
    e.wrap(2628, "RemMeansCommand: LoadHMMSet failed");
    throw;
  }
  if (hs_.kind == HSetKind::Tied || hs_.kind == HSetKind::Discrete)
    raise(2640, "RemMeansCommand: HMM is not continuous");
  if (hs_.opts.num_streams() != one.opts.num_streams())
    raise(2630, "RemMeansCommand: num streams incompatible");
  if (hs_.opts.parm_kind != one.opts.parm_kind) raise(2630, "RemMeansCommand: different parameter kinds");
  const HmmDef& m = *one.find_physical(fn);
  for (int s = 0; s < hs_.opts.num_streams(); ++s)
    if (hs_.opts.swidth[s] != one.opts.swidth[s])
      raise(2630, strf("RemMeansCommand: stream %d different size", s + 1));
  int nedit = 0;
  std::unordered_set<const MixPdf*> seen;
  for (HmmDef* h : hs_.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (size_t s = 0; s < h->states[i]->streams.size(); ++s)
        for (MixtureElem& me : h->states[i]->streams[s].mix) {
          if (!seen.insert(me.pdf.get()).second) continue;
          const std::vector<float>& src = m.states[1]->streams[s].mix[0].pdf->mean->v;
          std::vector<float>& tgt = me.pdf->mean->v;
          if (src.size() != tgt.size())
            raise(2630, strf("RemMean: vector sizes incompatible %d vs %d", static_cast<int>(src.size()),
                             static_cast<int>(tgt.size())));
          for (size_t k = 0; k < src.size(); ++k) tgt[k] -= src[k];
          ++nedit;
        }
  if (rep_.tracing(T_BID | 0x80)) rep_.printf(" RM: Mean subtracted from %d mixes\n", nedit);
}

// SW s n: HTK's SetStreamWidthCommand.
void HmmEditor::stream_width() {
  const int s = read_int("Stream", 1, 4);
  const int n = read_int("Stream width", 1, 2147483647);
  if (rep_.tracing(T_BID | T_MAC | 0x80)) rep_.printf("\nSW %d %d\n Changing stream width\n", s, n);
  if (s <= hs_.opts.num_streams() && hs_.opts.swidth[s - 1] == n) return;
  const int nedit = set_stream_width(hs_, s, n, rep_);
  if (rep_.tracing(T_BID | 0x80)) rep_.printf(" SW: Stream width changed for %d mixes\n", nedit);
}

// TR n: HTK's SetTraceCommand (the low four bits).
void HmmEditor::set_trace() {
  const int m = read_int("Trace level", 0, 31);
  if (rep_.tracing(T_BID)) rep_.printf("\nTR %d\n Adjusting trace level\n", m);
  rep_.set_trace((cmd_trace_ & 0xfff0) | (m & 0xf));
}

// CO: HTK's CompactCommand: models with the same transition matrix and
// states (or, when means and variances are macros, equivalent states)
// become one physical model; the new HMM list is written.
void HmmEditor::compact() {
  const std::string fn = read_string("CO hmmlist file name");
  if (rep_.tracing(T_BID)) rep_.printf("\nCO %s\n Create compact HMMList\n", fn.c_str());
  bool seen_mean = false, seen_var = false;
  for (const MacroEntry* m : hs_.table_order()) {
    if (m->type == 'm') seen_mean = seen_var = true;
    if (m->type == 'u') seen_mean = true;
    if (m->type == 'v' || m->type == 'i' || m->type == 'c' || m->type == 'x') seen_var = true;
  }
  const bool equiv_state = seen_mean && seen_var;
  auto equiv_states = [&](const StateInfo& a, const StateInfo& b) {
    if (a.streams.size() != b.streams.size()) return false;
    for (size_t s = 0; s < a.streams.size(); ++s) {
      const StreamElem &x = a.streams[s], &y = b.streams[s];
      if (x.num_mix() != y.num_mix()) return false;
      for (int m = 0; m < x.num_mix(); ++m) {
        if (x.num_mix() > 1 && x.mix[m].weight != y.mix[m].weight) return false;
        const MixPdf &p = *x.mix[m].pdf, &q = *y.mix[m].pdf;
        if (&p != &q && (p.mean != q.mean || p.var != q.var)) return false;
      }
    }
    return true;
  };
  auto equiv = [&](const HmmDef& a, const HmmDef& b) {
    if (a.num_states != b.num_states || a.trans != b.trans) return false;
    for (int i = 1; i + 1 < a.num_states; ++i) {
      const StateInfo *x = a.states[i].get(), *y = b.states[i].get();
      if (x != y && (!equiv_state || !equiv_states(*x, *y))) return false;
    }
    return true;
  };
  std::vector<HmmPtr> kept;
  std::unordered_map<const HmmDef*, HmmPtr> replaced;
  for (MacroEntry* m : hs_.table_order()) {
    if (m->type != 'h') continue;
    HmmPtr found;
    for (const HmmPtr& k : kept)
      if (equiv(*m->hmm, *k)) found = k;
    if (found) {
      if (rep_.tracing(T_DET)) rep_.printf("  %12s == %s\n", m->name.c_str(), found->name.c_str());
      replaced[m->hmm.get()] = found;
      hs_.delete_macro(*m);
    } else {
      if (rep_.tracing(T_DET)) rep_.printf("  %12s ++\n", m->name.c_str());
      kept.insert(kept.begin(), m->hmm);  // HTK searches its prepended list
    }
  }
  std::vector<std::pair<std::string, HmmPtr>> remap;
  for (MacroEntry* m : hs_.table_order())
    if (m->type == 'l') {
      auto it = replaced.find(m->hmm.get());
      if (it != replaced.end()) {
        remap.emplace_back(m->name, it->second);
        hs_.delete_macro(*m);
      }
    }
  for (auto& [lname, target] : remap) {
    hs_.add_macro('l', lname, hs_.edit_fidx).hmm = target;
    ++target->nuse;
  }
  save_hmm_list(hs_, fn);
  if (rep_.tracing(T_BID))
    rep_.printf(" CO: HMMs %d Logical %d Physical\n", hs_.num_logical(), hs_.num_physical());
}

// SH: HTK's ShowHMMSet (its ShowWhere remembers the last place printed,
// across models and commands).
void HmmEditor::show() {
  rep_.print("Summary of Current HMM Set\n");
  auto where = [&](int j, int s, int m) {
    if (j != show_state_) {
      rep_.printf("\n  State %d: ", j);
      show_stream_ = show_mix_ = -1;
      show_state_ = j;
    }
    if (s != show_stream_ && s != -1) {
      rep_.printf("\n    Stream %d: ", s);
      show_mix_ = -1;
      show_stream_ = s;
    }
    if (m != show_mix_ && m != -1) {
      rep_.printf("\n      Mix %d: ", m);
      show_mix_ = m;
    }
  };
  int n = 0;
  for (MacroEntry* e : hs_.table_order()) {
    if (e->type != 'h') continue;
    const HmmDef& h = *e->hmm;
    rep_.printf("\n%d.Name: %s", ++n, e->name.c_str());
    if (!h.trans->macro.empty()) rep_.printf("\n   TransP:  ~t:%s", h.trans->macro.c_str());
    for (int i = 2; i < h.num_states; ++i) {
      const StateInfo& si = *h.states[i - 1];
      if (!si.macro.empty()) where(i, -1, -1), rep_.printf(" ~s:%s", si.macro.c_str());
      for (size_t s = 0; s < si.streams.size(); ++s)
        for (int m = 0; m < si.streams[s].num_mix(); ++m) {
          const MixtureElem& me = si.streams[s].mix[m];
          if (!(me.weight > MINMIX)) continue;
          const int ss = static_cast<int>(s + 1);
          if (!me.pdf->macro.empty()) where(i, ss, m + 1), rep_.printf(" ~m:%s", me.pdf->macro.c_str());
          if (!me.pdf->mean->macro.empty())
            where(i, ss, m + 1), rep_.printf(" ~u:%s", me.pdf->mean->macro.c_str());
          if (me.pdf->var && !me.pdf->var->macro.empty())
            where(i, ss, m + 1), rep_.printf(" ~v:%s", me.pdf->var->macro.c_str());
        }
    }
  }
  rep_.print("\n------------\n");
  rep_.flush();
}

// HTK's PurgeMacros: macros no model uses any more are dropped (variance
// floors are kept), and models of use count 0.
void HmmEditor::purge_macros() {
  std::unordered_set<const void*> used;
  for (const HmmDef* h : hs_.physical_hmms()) {
    used.insert(h->trans.get());
    for (int i = 1; i + 1 < h->num_states; ++i) {
      const StateInfo* si = h->states[i].get();
      used.insert(si);
      if (si->weights) used.insert(si->weights.get());
      if (si->dur) used.insert(si->dur.get());
      for (const StreamElem& se : si->streams)
        for (const MixtureElem& me : se.mix) {
          used.insert(me.pdf.get());
          used.insert(me.pdf->mean.get());
          if (me.pdf->var) used.insert(me.pdf->var.get());
          if (me.pdf->inv) used.insert(me.pdf->inv.get());
        }
    }
  }
  for (MacroEntry* m : hs_.table_order()) {
    const void* obj = nullptr;
    switch (m->type) {
      case 's': obj = m->state.get(); break;
      case 'm': obj = m->mix.get(); break;
      case 't': obj = m->trans.get(); break;
      case 'i': case 'c': obj = m->tri.get(); break;
      case 'u': case 'w': case 'd': obj = m->vec.get(); break;
      case 'v':
        if (starts_with(m->name, "varFloor")) continue;
        obj = m->vec.get();
        break;
      case 'h': case 'l':
        // A model no logical name uses (HTK's nUse 0, as MT leaves its
        // copies in HTK 3.4.1) goes too.
        if (m->hmm->nuse == 0) hs_.delete_macro(*m);
        continue;
      default: continue;
    }
    if (!used.count(obj)) hs_.delete_macro(*m);
  }
}

void HmmEditor::finish() {
  fix_all_gconsts(hs_);
  purge_macros();
}

}  // namespace ghtk
