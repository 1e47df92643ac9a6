// HmmEditor's commands on mixtures, variance floors and regression trees:
// JO, HK, MD, PS, FA, FV, RC, RP, PR (the engines: mixture_join, mix_down,
// power_size, variance_floor, regression_tree).
#include <algorithm>
#include <cctype>
#include <iterator>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/edit/hmm_edit.h"
#include "hmmdefs/edit/mix_down.h"
#include "hmmdefs/edit/power_size.h"
#include "hmmdefs/edit/regression_tree.h"
#include "hmmdefs/edit/tied_conversion.h"
#include "hmmdefs/edit/variance_floor.h"
#include "hmmdefs/model/itemlist.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

constexpr double kFloatMax = 3.40282347e38;  // HTK's FLOAT_MAX
constexpr int kIntMax = 2147483647;
constexpr int kTraceSizes = 0x0080;  // HTK's T_SIZ

// HTK's MakeFN(fn, dir, ext): fn's base name without extension, in dir
// (fn's own directory when dir is ""), with extension ext.
std::string make_fn(const std::string& fn, const std::string& dir, const std::string& ext) {
  const std::string d = dir.empty() ? dir_of(fn) : dir;
  return join_path(d, strip_extension(base_name(fn)) + "." + ext);
}

}  // namespace

// HTK's test after an argument: is there more on this line (an optional
// argument or item list) before the newline?
bool HmmEditor::more_on_line() {
  while (pos_ < text_->size() && (*text_)[pos_] != '\n' &&
         std::isspace(static_cast<unsigned char>((*text_)[pos_])))
    ++pos_;
  return pos_ < text_->size() && (*text_)[pos_] != '\n';
}

// JO size floor: HTK's JoinSizeCommand.
void HmmEditor::join_size() {
  join_.size = read_int("JoinSize", 1, kIntMax);
  join_.floor = static_cast<float>(read_float("JoinFloor", 0.0, kFloatMax));
  if (rep_.tracing(T_BID))
    rep_.printf("\nJO %d %.2f\n Set size and floor for pdf tying\n", join_.size, join_.floor);
}

// HK kind: HTK's SetHSetKindCommand; only continuous -> tied converts.
void HmmEditor::set_hset_kind() {
  const std::string k = read_string("HK HMMSet kind");
  if (rep_.tracing(T_BID)) rep_.printf("\nHK %s\n Set HMMSet kind of currently loaded HMM set\n", k.c_str());
  static const std::pair<const char*, HSetKind> kinds[] = {
      {"PLAINHS", HSetKind::Plain}, {"SHAREDHS", HSetKind::Shared},
      {"TIEDHS", HSetKind::Tied}, {"DISCRETEHS", HSetKind::Discrete}};
  const auto* it = std::find_if(std::begin(kinds), std::end(kinds), [&](const auto& p) { return k == p.first; });
  if (it == std::end(kinds)) raise(2632, "SetHSetKindCommand: Unknown HMMSet kind " + k);
  const HSetKind to = it->second;
  if (hs_.kind == to) return;
  const bool continuous = hs_.kind == HSetKind::Plain || hs_.kind == HSetKind::Shared;
  int rebuilt = 0;
  if (continuous && to == HSetKind::Tied)
    rebuilt = convert_to_tied(hs_, settings_.tied_mix_name, join_.floor);
  else if (!(hs_.kind == HSetKind::Plain && to == HSetKind::Shared))
    raise(2640, "SetHSetKindCommand: conversion to " + k + " not implemented");
  hs_.kind = to;
  if (rep_.tracing(T_BID | kTraceSizes)) rep_.printf(" HK: Rebuilt %d streams\n", rebuilt);
}

// MD n {items}: HTK's MixDownCommand.
void HmmEditor::mix_down_cmd() {
  const int trg = read_int("MD: Mix Target", 1, kIntMax);
  if (rep_.tracing(T_BID)) rep_.printf("Executing Mix Down Command to %d\n", trg);
  if (hs_.kind == HSetKind::Tied || hs_.kind == HSetKind::Discrete)
    raise(2640, "MixDownCommand: MixDown only possible for continuous models");
  ItemList l = parse_item_list(*text_, pos_, hs_, 'p');
  if (l.empty()) {
    rep_.warning(2631, "MixDownCommand: No mixtures to decrease!");
    return;
  }
  mix_down(l, trg, rep_);
}

// PS avg power [its]: HTK's PowerSizeCommand.
void HmmEditor::power_size_cmd() {
  PowerSizeArgs a;
  a.avg_num_mix = static_cast<float>(read_float("AvgNumMix", 1.1, 1000));
  a.power = static_cast<float>(read_float("Power", 0.1, 10));
  if (more_on_line()) a.its_remaining = static_cast<float>(read_float("NumItsRemaining", 1, 100));
  if (!stats_loaded_)
    raise(2672, "ControlSizeCommand: Use LoadStats (LS <whatever-dir/stats>) before doing this.");
  power_size(hs_, trees_.occupations(), a, gc_threshold_, split_counts_, rep_);
}

// FA scale: HTK's FloorAverageCommand.
void HmmEditor::floor_average() {
  if (!stats_loaded_) raise(1, "FloorAverageCommand: stats must be loaded before calling FA");
  const float scale = static_cast<float>(read_float("Variance Scale Value", 0.0, kFloatMax));
  floor_variances_by_average(hs_, trees_.occupations(), scale, settings_.apply_var_floor, rep_);
}

// FV file: HTK's FloorVectorCommand.
void HmmEditor::floor_vector() {
  const std::string fn = read_string("FV file containing variance floor value(s)");
  if (rep_.tracing(T_BID)) rep_.printf("\nFV: loading variance floor(s) from file %s\n", fn.c_str());
  if (hs_.kind == HSetKind::Tied || hs_.kind == HSetKind::Discrete)
    raise(2640, "FloorVectorCommand: Only possible for continuous models");
  std::string text;
  try {
    text = read_file(fn, 5010, "InitSource");
  } catch (HtkError&) {
    throw HtkError(5010, "InitSource: Cannot open source file " + fn)
        .wrap(2610, "FloorVectorCommand: Can't open file");
  }
  load_variance_floors(hs_, text, fn, settings_.apply_var_floor, rep_);
}

// RC n id [{items}]: HTK's RegClassesCommand. The tree and its base
// classes go to id.tree and id.base in the -M directory; the models are
// then not saved (as in HTK).
void HmmEditor::regression_classes() {
  const int n = read_int("Maximum number of terminal nodes is 256", 0, 256);
  const std::string id = read_string("RC regression trees identifier");
  if (rep_.tracing(T_BID)) {
    rep_.printf("\nRC %d %s\n Building regression tree with %d terminals\n", n, id.c_str(), n);
    rep_.printf("Creating regression class tree with ident %s.tree and baseclass %s.base\n", id.c_str(),
                id.c_str());
    rep_.flush();
  }
  std::unordered_set<const StreamElem*> non_speech;
  if (more_on_line()) {
    const ItemList l = parse_item_list(*text_, pos_, hs_, 'p');
    for (const Item& it : l.items) non_speech.insert(&it.stream_elem());
  }
  if (!stats_loaded_)
    raise(2672, "InitRegTree: Building regression classes must load the stats file!\n");
  const RegressionTree t = build_regression_tree(hs_, trees_.occupations(), non_speech, n, rep_);
  const std::string tree_file = make_fn(id, settings_.out_dir, "tree");
  const std::string base_file = make_fn(id, settings_.out_dir, "base");
  const std::string bname = make_fn(id, "", "base");
  auto write = [](const std::string& file, const std::string& text, const std::string& shown) {
    try {
      write_file_atomic(file, text);
    } catch (HtkError&) {
      raise(999, "RC: Cannot create output file " + shown);
    }
  };
  write(tree_file, format_regression_tree(t, make_fn(id, "", "tree"), bname), tree_file);
  write(base_file,
        format_base_classes(t, bname, settings_.mmf_id_mask, hs_.opts.num_streams() == 1), bname);
  // HTK then loads the base classes back, and its reader wants a
  // <STREAMINFO> its writer never puts there.
  if (hs_.opts.num_streams() != 1)
    raise(999, "<STREAMINFO> must be specified in multiple stream base classes");
  check_base_classes(t);
  save_models_ = false;
}

// HTK's CheckBaseClass on the classes it reads back: each Gaussian indexed
// when the set was loaded must be there once. Gaussians made since (MU's
// halves, which share their original's index here and have none in HTK)
// do not count, nor do those merged away (MD): HTK's 999 then.
void HmmEditor::check_base_classes(const RegressionTree& t) {
  std::unordered_map<int, int> per_index;
  for (const RegComponent& c : t.comps)
    if (c.pdf->index > 0) ++per_index[c.pdf->index];
  int ncomp = 0;
  for (const auto& [index, n] : per_index) ncomp += n == 1 ? 1 : 0;
  if (ncomp != hs_.num_mix_indexed())
    throw HtkError(999, strf("Components missing from Base Class list (%d %d)", ncomp,
                             hs_.num_mix_indexed()))
        .wrap(999, "BaseClass check failed");
}

// PR: HTK's ProjectCommand needs a semi-tied transform (HERest's HLT
// adaptation), which no set loaded here has: HTK's error for that case.
void HmmEditor::project() {
  raise(999, "Can not only project with semitied XForm and PROJSIZE>0");
}

// RP i1 .. iN: HTK's ReOrderFeaturesCommand: element k of every mean,
// variance and of varFloor1 becomes element i_k.
void HmmEditor::reorder_features() {
  const int n = hs_.opts.vec_size;
  std::vector<int> frv(n);
  for (int& i : frv) i = read_int("Feature index", 1, n);
  if (hs_.kind == HSetKind::Tied || hs_.kind == HSetKind::Discrete)
    raise(2690, "ReOrderFeaturesCommand: only continuous feature systems supported");
  auto reorder = [&](std::vector<float>& v) {
    std::vector<float> t(n);
    for (int k = 0; k < n; ++k) t[k] = v[frv[k] - 1];
    v = t;
  };
  std::unordered_set<const MixPdf*> seen;
  for (HmmDef* h : hs_.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (StreamElem& se : h->states[i]->streams)
        for (MixtureElem& me : se.mix) {
          if (!seen.insert(me.pdf.get()).second) continue;
          if (me.pdf->ckind != CovKind::Diag) raise(2690, "ReOrderFeaturesCommand: CovKind not DIAGC");
          reorder(me.pdf->mean->v);
          reorder(me.pdf->var->v);
        }
  MacroEntry* vf = hs_.find_macro('v', "varFloor1");
  if (!vf) raise(2623, "ReOrderFeaturesCommand: variance floor macro varFloor1 not found");
  reorder(vf->vec->v);
  if (rep_.tracing(T_BID))
    rep_.printf(" RF: Parameters re-ordered according to %d, %d, %d, ...\n", frv[0], frv[1], frv[2]);
}

}  // namespace ghtk
