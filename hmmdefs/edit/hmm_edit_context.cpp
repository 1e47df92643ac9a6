// HmmEditor's commands for context-dependent models: CL, LS, RO, QS, TB,
// TC/NC, ST, LT, AU (the engines: context_models, decision_tree,
// state_clustering).
#include <cctype>

#include "hmmdefs/edit/context_models.h"
#include "hmmdefs/edit/duplicate.h"
#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/edit/hmm_edit.h"
#include "hmmdefs/edit/state_clustering.h"
#include "hmmdefs/edit/token_source.h"
#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/model/itemlist.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

// An HMM list for CL or AU (HTK's MakeHMMSet in `command`).
std::vector<HmmListEntry> read_list(const std::string& fn, const char* command) {
  try {
    return read_hmm_list(fn);
  } catch (HtkError& e) {
    e.wrap(2628, strf("%s: MakeHMMSet failed", command));
    throw;
  }
}

}  // namespace

// CL listfile: HTK's CloneCommand.
void HmmEditor::clone() {
  const std::string fn = read_string("CL hmmlist file name");
  if (rep_.tracing(T_BID)) rep_.printf("\nCL %s\n Cloning current hmms to produce new set\n", fn.c_str());
  const std::vector<HmmListEntry> list = read_list(fn, "CloneCommand");
  clone_to_list(hs_, list);
}

// MT listfile: HTK's MakeTriCommand.
void HmmEditor::make_triphones() {
  const std::string fn = read_string("MT hmmlist file name");
  if (rep_.tracing(T_BID)) rep_.printf("\nMT %s\n Converting current biphones to triphones\n", fn.c_str());
  const std::vector<HmmListEntry> list = read_list(fn, "MakeTriCommand");
  const TriphoneCounts n = ghtk::make_triphones(hs_, list);
  if (rep_.tracing(T_BID))
    rep_.printf(" MT: %d distinct triphones, %d non-triphones\n", n.triphones, n.others);
}

// DP types n id1 .. idn: HTK's DuplicateCommand.
void HmmEditor::duplicate() {
  const std::string what = read_string("DP macro types");
  const int n = read_int("No. Duplicates", 1, 2147483647);
  if (rep_.tracing(T_BID | T_MAC))
    rep_.printf("\nDP %s %d 'id1' ..\n Duplicating current HMMSet\n", what.c_str(), n);
  stats_loaded_ = true;  // as HTK, whose hooks now hold other things
  DupCounts total;
  const std::vector<MacroEntry*> table = hs_.table_order();
  for (int i = 0; i < n; ++i) {
    const std::string id = read_string("DP macro name extension");
    if (rep_.tracing(T_IND)) rep_.printf("  Duplicating for id == '%s'\n", id.c_str());
    const DupCounts c = duplicate_set(hs_, table, what, id, rep_);
    total.logical += c.logical;
    total.physical += c.physical;
  }
  if (rep_.tracing(T_BID))
    rep_.printf(" DP: HMMSet Duplicated for %d ids for %d / %d new models\n", n, total.logical,
                total.physical);
}

// LS: HTK's LoadStatsFile: "index name count occ2 occ3 ..." per model.
void HmmEditor::load_stats(const std::string& file, bool ls_command) {
  if (ls_command && rep_.tracing(T_BID)) rep_.printf("\nLS %s\n Loading state occupation stats\n", file.c_str());
  const std::string text = read_source_file(file, 7210, "LoadStatsFile: Can't open file");
  int lines = 0;
  long occ_n = 0;
  double occ_sum = 0.0;
  TokenSource src{text};
  auto token = [&](std::string& out) { return src.next(out); };
  std::string tok;
  while (token(tok) && parse_long(tok)) {
    ++lines;
    std::string name, count;
    if (!token(name) || !token(count) || !parse_long(count))
      raise(7250, strf("LoadStatsFile: Format error in file %s line %d", file.c_str(), lines));
    HmmDef* h = hs_.find_logical(name);
    if (!h) raise(7251, strf("LoadStatsFile: unknown model %s at line %d", name.c_str(), lines));
    for (int i = 2; i < h->num_states; ++i) {
      std::optional<double> x;
      if (token(tok)) x = parse_double(tok);
      if (!x)
        raise(7250, strf("LoadStatsFile: Float format error file %s line %d\n", file.c_str(), lines));
      const float occ = static_cast<float>(*x);
      trees_.set_occupation(h->states[i - 1].get(), occ);
      occ_sum += occ;
      ++occ_n;
    }
  }
  if (rep_.tracing(T_BID))
    rep_.printf("  Stats loaded for %d models\n  Mean Occupation Count = %f\n", lines, occ_sum / occ_n);
  stats_loaded_ = true;
}

// RO thresh [statsfile]: HTK's RemOutliersCommand.
void HmmEditor::outliers() {
  const float t = static_cast<float>(read_float("Outlier Occupancy Threshold", 0.0, 3.40282347e38));
  trees_.set_outlier_threshold(t);
  if (rep_.tracing(T_BID)) rep_.printf("RO %.2f ''\n Setting outlier threshold for clustering\n", t);
  while (pos_ < text_->size() && (*text_)[pos_] != '\n' &&
         std::isspace(static_cast<unsigned char>((*text_)[pos_])))
    ++pos_;
  if (pos_ >= text_->size() || (*text_)[pos_] == '\n') return;
  const std::string file = read_string("RO stats file name");
  if (rep_.tracing(T_BID)) rep_.printf(" RO->LS %s\n  and loading state occupation stats\n", file.c_str());
  if (stats_loaded_) rep_.warning(2655, "RemOutliersCommand: Stats already loaded");
  else load_stats(file, false);
}

// QS name {patterns}: HTK's QuestionCommand and LoadQuestion.
void HmmEditor::question() {
  TreeQuestion q;
  q.name = read_string("QS question name");
  skip_space();
  const size_t start = pos_;
  ItemList l = parse_item_list(*text_, pos_, hs_, 'h');
  const std::string pattern = text_->substr(start, pos_ - start);
  if (rep_.tracing(0x200)) rep_.printf("\nQS %s %s Define question\n", q.name.c_str(), pattern.c_str());
  if (l.empty()) {
    rep_.warning(2631, strf("QuestionCommand: No items for question %s\n", q.name.c_str()));
    return;
  }
  for (const Item& it : l.items) q.models.insert(it.hmm);
  q.patterns = question_patterns(pattern);
  const int refs = static_cast<int>(l.items.size());
  trees_.add_question(std::move(q));
  if (rep_.tracing(0x200)) rep_.printf(" QS: Refers to %d of %d models\n", refs, hs_.num_logical());
}

// TB thresh macro {items}: HTK's TreeBuildCommand.
void HmmEditor::tree_build(bool in_sequence) {
  const float thresh = static_cast<float>(read_float("Tree build threshold", 0.0, 3.40282347e38));
  const std::string mac = read_string("TB macro name");
  if (rep_.tracing(T_BID | 0xf500)) rep_.printf("\nTB %.2f %s {}\n Tree based clustering\n", thresh, mac.c_str());
  if (trees_.has_trees() && !in_sequence)
    raise(2640, "TreeBuildCommand: TB commands must be in sequence");
  if (!stats_loaded_) raise(2655, "TreeBuildCommand: No stats loaded - use LS command");
  if (mac.size() > 20)
    rep_.warning(2639, strf("TreeBuildCommand: %s is rather long for a macro name", mac.c_str()));
  ItemList l = parse_item_list(*text_, pos_, hs_, ' ');
  if (l.empty()) {
    rep_.warning(2631, strf("TreeBuildCommand: No items to cluster for %s\n", mac.c_str()));
    return;
  }
  if (l.type == 'h') raise(7399, "TreeBuildCommand: trees of whole models (type h) are not supported");
  if (l.type != 's') raise(2640, strf("TreeBuildCommand: Type %c not implemented", l.type));
  trees_.build(hs_, l, thresh, mac, use_leaf_stats_, rep_);
}

// TC thresh macro {items} / NC n macro {items}: HTK's ClusterCommand.
void HmmEditor::cluster(bool n_clusters) {
  StateClusterRequest req;
  if (n_clusters) req.num_clusters = read_int("No. clusters", 1, 2147483647);
  else req.threshold = static_cast<float>(read_float("Cluster threshold", 0.0, 3.40282347e38));
  req.macro = read_string(n_clusters ? "NC macro name" : "TC macro name");
  if (rep_.tracing(T_BID | 0x100)) {
    if (n_clusters)
      rep_.printf("\nNC %d %s {}\n Cluster items into N groups\n", req.num_clusters, req.macro.c_str());
    else
      rep_.printf("\nTC %.2f %s {}\n Cluster items until threshold exceeded\n", req.threshold,
                  req.macro.c_str());
  }
  if (req.macro.size() > 20)
    rep_.warning(2639, strf("ClusterCommand: %s is rather long for a macro name", req.macro.c_str()));
  ItemList l = parse_item_list(*text_, pos_, hs_, ' ');
  if (l.empty()) {
    rep_.warning(2631, strf("ClusterCommand: No items to cluster for %s\n", req.macro.c_str()));
    return;
  }
  if (stats_loaded_) req.occupations = &trees_.occupations();
  req.outlier_threshold = trees_.outlier_threshold();
  const int items = static_cast<int>(l.items.size());
  const int clusters = cluster_states(hs_, l, req, rep_);
  cluster_items_ += items;
  cluster_total_ += clusters;
  if (rep_.tracing(T_BID))
    rep_.printf("\n %cC: Stats %d->%d [%.1f%%] { %d->%d [%.1f%%] total }\n", n_clusters ? 'N' : 'T',
                items, clusters, clusters * 100.0 / items, cluster_items_, cluster_total_,
                cluster_total_ * 100.0 / cluster_items_);
}

// ST file: HTK's ShowTreesCommand.
void HmmEditor::show_trees() {
  const std::string fn = read_string("ST trees file name");
  if (rep_.tracing(T_BID)) rep_.printf("\nST %s\n Writing current questions/trees to file\n", fn.c_str());
  write_file_atomic(fn, trees_.format_trees(), 2611);
}

// LT file: HTK's LoadTreesCommand.
void HmmEditor::load_trees() {
  const std::string fn = read_string("LT trees files name");
  if (rep_.tracing(T_BID)) rep_.printf("\nLT %s Loading questions/trees from file\n", fn.c_str());
  trees_.load_trees(read_file(fn, 2610, "LoadTreesCommand"), hs_);
}

// AU listfile: HTK's AddUnseenCommand.
void HmmEditor::add_unseen() {
  const std::string fn = read_string("AU hmmlist file name");
  if (rep_.tracing(T_BID | 0x400))
    rep_.printf("\nAU %s\n Creating HMMset using trees to add unseen triphones\n", fn.c_str());
  if (!trees_.has_trees()) raise(2662, "AddUnseenCommand: there are no existing trees");
  const std::vector<HmmListEntry> list = read_list(fn, "AddUnseenCommand");
  const int old_l = hs_.num_logical(), old_p = hs_.num_physical();
  trees_.add_unseen(hs_, list, rep_);
  if (rep_.tracing(T_BID))
    rep_.printf(" AU: %d Log/%d Phys created from %d Log/%d Phys\n", hs_.num_logical(),
                hs_.num_physical(), old_l, old_p);
}

}  // namespace ghtk
