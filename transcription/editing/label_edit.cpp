// HLEd: splitting a label list into its levels, running the script on the
// current level, and merging the levels back (or writing them as
// alternatives for SP), as HTK's EditFile does.
#include "transcription/editing/label_edit.h"

#include <cmath>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

LabelEditor::LabelEditor(const EditScript& script, const LabelEditOptions& options)
    : script_(script), opt_(options), find_counts_(script.num_finds, 0) {}

int LabelEditor::new_node(const std::string& name, double start, double end) {
  Node n;
  n.name = name;
  n.start = start;
  n.end = end;
  n.aux.assign(max_aux_, "");
  n.aux_score.assign(max_aux_, 0.0f);
  pool_.push_back(std::move(n));
  return static_cast<int>(pool_.size() - 1);
}

LabelEditor::List* LabelEditor::level(int n) {
  if (n == top_) n = 1;
  else if (n == 1) n = top_;
  if (n > static_cast<int>(levels_.size()))
    raise(6570, strf("GetLabelList: n[%d] > numLists[%d]", n, static_cast<int>(levels_.size())));
  return &levels_[n - 1];
}

namespace {

double time_in(int64_t t) { return static_cast<double>(t); }
// HTK keeps times as doubles and writes them with %.0f; negative = absent.
int64_t time_out(double t) { return t < 0.0 ? -1 : static_cast<int64_t>(std::nearbyint(t)); }

bool by_time_before(double s1, double e1, double s2, double e2) {
  return s1 < s2 || (s1 == s2 && e1 < e2);
}

}  // namespace

Transcription LabelEditor::edit(const Transcription& in, Reporter& rep) {
  counts_ = {};
  tri_strip_ = false;  // HTK resets IT per file, not per alternative
  Transcription out;
  for (const LabelList& rl : in.alternatives) edit_list(rl, rep, out);
  if (opt_.no_bounds)
    for (LabelList& ll : out.alternatives)
      for (Label& l : ll.labels) l.start = l.end = -1;
  return out;
}

void LabelEditor::edit_list(LabelList rl, Reporter& rep, Transcription& out) {
  if (script_.sort_first) {
    // HTK's selection sort, swapping the first earliest label into place.
    auto& v = rl.labels;
    for (size_t i = 0; i < v.size(); ++i) {
      size_t sw = i;
      for (size_t j = i + 1; j < v.size(); ++j)
        if (by_time_before(time_in(v[j].start), time_in(v[j].end), time_in(v[sw].start),
                           time_in(v[sw].end)))
          sw = j;
      std::swap(v[i], v[sw]);
    }
  }
  // Split: level 1 holds the labels, level k+1 the aux level k labels,
  // each spanning up to the next label of its level.
  pool_.clear();
  levels_.clear();
  top_ = 1;
  max_aux_ = rl.max_aux();
  levels_.emplace_back();
  for (const Label& l : rl.labels) {
    int id = new_node(l.name, time_in(l.start), time_in(l.end));
    Node& n = pool_[id];
    n.score = static_cast<float>(l.score.value_or(0.0));
    for (size_t k = 0; k < l.aux_names.size(); ++k) {
      n.aux[k] = l.aux_names[k];
      n.aux_score[k] = static_cast<float>(l.aux_scores[k].value_or(0.0));
    }
    levels_[0].push_back(id);
  }
  for (size_t lev = 0; lev < max_aux_; ++lev) {
    List ll;
    int c = -1;
    for (int l : levels_[0]) {
      if (!pool_[l].aux[lev].empty()) {
        c = new_node(pool_[l].aux[lev], pool_[l].start, pool_[l].end);
        pool_[c].score = pool_[l].aux_score[lev];
        pool_[c].parent = l;
        pool_[l].aux[lev].clear();  // its score stays, as in HTK
        ll.push_back(c);
      } else if (c >= 0) {
        pool_[c].end = pool_[l].end;
      }
    }
    levels_.push_back(std::move(ll));
  }
  int clev = 1;
  List* ll = level(1);
  for (size_t i = 0; i < script_.cmds.size(); ++i) run(script_.cmds[i], i == 0, ll, clev, rep);

  auto to_label = [&](const Node& n, bool with_aux) {
    Label l;
    l.start = time_out(n.start);
    l.end = time_out(n.end);
    l.name = n.name;
    l.score = n.score;
    if (with_aux) {
      l.aux_names = n.aux;
      for (size_t k = 0; k < n.aux.size(); ++k) l.aux_scores.push_back(n.aux_score[k]);
    }
    return l;
  };
  if (script_.split_levels) {
    for (const List& lev : levels_) {
      if (lev.empty()) continue;
      LabelList o;
      for (int id : lev) o.labels.push_back(to_label(pool_[id], false));
      out.alternatives.push_back(std::move(o));
    }
    return;
  }
  size_t idx = 0;  // merge the non-empty levels back as aux levels 1, 2, ...
  for (size_t lev = 1; lev < levels_.size(); ++lev) {
    if (levels_[lev].empty()) continue;
    for (int c : levels_[lev]) {
      Node& p = pool_[pool_[c].parent];
      p.aux[idx] = pool_[c].name;
      p.aux_score[idx] = pool_[c].score;
    }
    ++idx;
  }
  LabelList o;
  for (int id : levels_[0]) o.labels.push_back(to_label(pool_[id], true));
  out.alternatives.push_back(std::move(o));
}

void LabelEditor::run(const EditCmd& cmd, bool first, List*& ll, int& clev, Reporter& rep) {
  if (cmd.op == EdOp::Sort && levels_.size() > 1)
    raise(1231, "EditFile: Cannot perform SO on multilevel");
  if ((cmd.op == EdOp::Expand || cmd.op == EdOp::FillGaps || cmd.op == EdOp::InsertSil) &&
      clev > 1)
    raise(1231, "EditFile: Cannot perform EX/FG/IS on level>1");
  if (cmd.op != EdOp::Change || first) change_base_.reset();
  if (cmd.op == EdOp::TriStrip) tri_strip_ = !tri_strip_;
  if (!ll) return;  // after ML to a missing level, HTK skips everything
  const auto& a = cmd.args;
  auto arg = [&](size_t i) { return i < a.size() ? &a[i] : nullptr; };
  switch (cmd.op) {
    case EdOp::Find: find(*ll, cmd); break;
    case EdOp::Change: counts_.changes += change(*ll, cmd); break;
    case EdOp::Replace: counts_.replaces += replace(*ll, cmd); break;
    case EdOp::Merge: counts_.merges += merge(*ll, cmd); break;
    case EdOp::LeftCtx: counts_.changes += triphonise(*ll, true, false, arg(0), arg(0)); break;
    case EdOp::RightCtx: counts_.changes += triphonise(*ll, false, true, arg(0), arg(0)); break;
    case EdOp::TriCtx:
      counts_.changes += triphonise(*ll, true, true, arg(0), a.size() == 2 ? arg(1) : arg(0));
      break;
    case EdOp::Delete: counts_.deletes += remove(*ll, cmd); break;
    case EdOp::DelLevel: delete_level(cmd.level ? cmd.level : clev); break;
    case EdOp::Expand: counts_.adds += expand(*ll); break;
    case EdOp::FillGaps: counts_.adds += fill_gaps(*ll, a[0]); break;
    case EdOp::InsertSil: counts_.adds += insert_sil(*ll, cmd); break;
    case EdOp::Sort: sort(*ll); break;
    case EdOp::SetLevel:
      clev = cmd.level;
      if (clev > static_cast<int>(levels_.size())) {
        ll = nullptr;
        rep.warning(1231, strf("EditLevel: Level %d does not exist", clev));
      } else {
        ll = level(clev);
      }
      break;
    default: break;
  }
}

void LabelEditor::delete_level(int lev) {
  List* ll;
  if (lev == 1) {
    // Level 1 cannot go: the first non-empty level takes its place (its
    // labels become level-1 labels again) and is emptied.
    int n = static_cast<int>(levels_.size());
    if (n == 1) raise(1231, "DeleteLevel: Cannot delete last levels");
    for (lev = 2; lev <= n; ++lev) {
      if (!levels_[lev - 1].empty()) break;
      if (lev == n) raise(1231, "DeleteLevel: Cannot delete final level");
    }
    ll = &levels_[lev - 1];
    levels_[0].clear();
    for (int c : *ll) {
      int p = pool_[c].parent;
      pool_[p].start = pool_[c].start;
      pool_[p].end = pool_[c].end;
      pool_[p].name = pool_[c].name;
      pool_[p].score = pool_[c].score;
      levels_[0].push_back(p);
    }
    top_ = lev;
  } else {
    if (lev > static_cast<int>(levels_.size()))
      raise(6570, strf("GetLabelList: n[%d] > numLists[%d]", lev,
                       static_cast<int>(levels_.size())));
    ll = &levels_[lev - 1];
  }
  ll->clear();
}

std::string LabelEditor::find_totals() const {
  if (script_.num_finds == 0) return "";
  std::string s = "Find Totals:\n";
  for (auto c = script_.cmds.rbegin(); c != script_.cmds.rend(); ++c)
    if (c->op == EdOp::Find)
      s += strf(" %4d  %s-%s+%s\n", find_counts_[c->find_index], c->args[0].c_str(),
                c->args[1].c_str(), c->args[2].c_str());
  return s;
}

}  // namespace ghtk
