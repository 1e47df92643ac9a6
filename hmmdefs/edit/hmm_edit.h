// HHEd's editing commands on a loaded HMM set, as HTK 3.4.1 applies them:
//   AT i j prob {items}  add a transition (rows renormalised)
//   RT i j {items}       remove a transition
//   MU n {items}         split mixtures up to n (MU +n: by n) by HTK's rule
//   TI name {items}      tie states, transition matrices, mixtures, means,
//                        variances into macro `name`
//   UT {items}           untie
//   MM name {items}      make each item that is no macro a macro
//   CL listfile          clone the models into those of an HMM list
//                        (context-dependent models from their base models)
//   CO listfile          compact identical models, write the new HMM list
//   RN id                set the <HMMSETID>
//   SK kind              set the parameter kind
//   FC                   diagonal covariances become full ones
//   SS n, SU n w1..wn    split into n data streams (standard or given widths)
//   SW s n               set the width of stream s
//   UF file              new macros go to MMF file
//   RM hmmfile           subtract that model's first mean from every mean
//   LS statsfile         load HERest's -s state occupations
//   RO thresh [statsfile] outlier threshold for TB (and LS)
//   QS name {patterns}   define a question for TB
//   TB thresh root {items} decision-tree clustering of states, tied to
//                        macros root1, root2, ...
//   TC thresh name {items}, NC n name {items}  data-driven state clustering
//   ST treesfile         write the questions and trees
//   LT treesfile         load questions and trees written by ST
//   AU listfile          add unseen models of a list, made from the trees
//   TR n                 set the trace level
//   SH                   show the set's macros
//   JO size floor        pool size and weight floor for TI of pdfs
//   HK kind              set the set's kind (PLAINHS/SHAREDHS -> TIEDHS
//                        converts; others HtkError 2640 as HTK)
//   MD n {items}         merge mixtures down to n components
//   PS avg power [its]   mixture sizes from the state occupations
//   FA scale             variance floors from the average variances
//   FV file              variance floors from a file
//   RC n id [{items}]    regression class tree (files id.tree, id.base)
//   RP i1 .. iN          reorder the features of means and variances
//   DP types n id1 ..    duplicate the set, names suffixed by the ids
//   MT listfile          make triphones from left and right biphones
//   PR                   project a semi-tied set (rejected: no HLT here)
//   XF file              attach the input transform of a file (~j macro)
// Trace lines (HTK's -T 1 lines of each command) go to the Reporter.
#pragma once
#include <string>

#include "hmmdefs/edit/decision_tree.h"
#include "hmmdefs/edit/mixture_join.h"
#include "hmmdefs/edit/mixture_split.h"
#include "hmmdefs/edit/regression_tree.h"
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Reporter;

// HHEd's settings (its configuration and -M) that commands depend on.
struct EditSettings {
  bool use_leaf_stats = true;   // HHED: USELEAFSTATS
  bool apply_var_floor = true;  // HHED: APPLYVFLOOR
  std::string mmf_id_mask = "*";  // HHED: MMFIDMASK (RC's base classes)
  std::string out_dir;          // -M: where RC writes its files
  std::string tied_mix_name = "TM";  // HHED: TIEDMIXNAME (HK's pool names)
};

class HmmEditor {
 public:
  // use_leaf_stats: HHEd's USELEAFSTATS (TB gives tied states their
  // cluster's statistics).
  HmmEditor(HmmSet& hs, Reporter& rep, bool use_leaf_stats = true);
  HmmEditor(HmmSet& hs, Reporter& rep, const EditSettings& settings);
  // Runs every command of an edit script (text; name for messages).
  // HtkError 2650 for an unknown command or a missing blank after it.
  void run_script(const std::string& text, const std::string& name);
  // HTK's end of editing: fixes gConsts and drops macros nothing uses.
  void finish();
  // False after RC, which (as HTK's) leaves the models unsaved.
  bool saves_models() const { return save_models_; }

 private:
  void edit_trans(bool adding);
  void set_input_xform();
  void mix_up();
  void tie();
  void untie();
  void compact();
  void clone();
  void make_macros();
  void split(bool user_widths);
  void stream_width();
  void use_file();
  void remove_means();
  void run_command(const std::string& cmd, const std::string& last, const std::string& name);
  void load_stats(const std::string& file, bool ls_command);
  void outliers();
  void question();
  void tree_build(bool in_sequence);
  void cluster(bool n_clusters);
  void show_trees();
  void load_trees();
  void add_unseen();
  void set_trace();
  void show();
  void purge_macros();
  void join_size();
  void set_hset_kind();
  void mix_down_cmd();
  void power_size_cmd();
  void floor_average();
  void floor_vector();
  void regression_classes();
  void check_base_classes(const RegressionTree& t);
  void reorder_features();
  void duplicate();
  void make_triphones();
  void project();
  bool more_on_line();
  int read_int(const char* what, int lo, int hi);
  double read_float(const char* what, double lo, double hi);
  std::string read_string(const char* what);
  void skip_space();

  HmmSet& hs_;
  Reporter& rep_;
  const std::string* text_ = nullptr;
  size_t pos_ = 0;
  bool use_leaf_stats_;
  EditSettings settings_;
  bool save_models_ = true;
  JoinSettings join_;
  float gc_threshold_ = 0.0f;  // HTK's meanGC - 4 stdGC of the last MU
  SplitCounts split_counts_;   // PS's split counts (HTK's hooks)
  TreeClustering trees_;
  bool stats_loaded_ = false;
  int cluster_items_ = 0, cluster_total_ = 0;  // TC/NC totals
  int cmd_trace_;  // the -T level (HTK cmdTrace)
  int show_state_ = -1, show_stream_ = -1, show_mix_ = -1;  // HTK's ShowWhere memory
};

}  // namespace ghtk
