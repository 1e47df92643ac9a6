// HLEd's label editing: applies an edit script to each alternative of a
// transcription as HTK 3.4.1's HLEd does, including its handling of label
// levels (each aux level is edited as a list of its own, then merged back)
// and its quirks (CH sequences act simultaneously, TC/LC leave the ends
// without context unless a boundary label is given, ...).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/dict/dict.h"
#include "htkio/labels/label.h"
#include "transcription/editing/edit_script.h"

namespace ghtk {

struct LabelEditOptions {
  double min_gap = 50000.0;          // -g: FG fills gaps longer than this (100 ns)
  const Dictionary* dict = nullptr;  // -d: EX expands words to their first pronunciation
  bool no_bounds = false;            // -b: drop all times on output
};

class LabelEditor {
 public:
  LabelEditor(const EditScript& script, const LabelEditOptions& options);

  // Edits one label file's transcription. Warnings (a missing level) go to
  // rep. Throws HtkError 1230-1232, 1290, 6570 as HTK does.
  Transcription edit(const Transcription& in, Reporter& rep);

  // HTK's closing report of the FI counts ("" when the script has none).
  std::string find_totals() const;

  // Counts of the last edit() (HLEd -T 1 prints them).
  struct Counts {
    int adds = 0, deletes = 0, replaces = 0, changes = 0, merges = 0;
  };
  const Counts& counts() const { return counts_; }

 private:
  struct Node {
    std::string name;
    double start = -1, end = -1;
    float score = 0;
    std::vector<std::string> aux;  // level-1 labels: aux names ("" = none)
    std::vector<float> aux_score;
    int parent = -1;  // level labels: the level-1 node they belong to
  };
  using List = std::vector<int>;  // node indices, in order

  bool same(const std::string& a, const std::string& b) const;
  bool in_list(const std::string* id, const std::vector<std::string>& list) const;
  bool in_context(const std::vector<std::string>& names, size_t i,
                  const std::vector<std::string>* lc, const std::vector<std::string>* rc,
                  const std::string& item) const;
  const std::vector<std::string>* context_arg(const std::string& arg) const;
  int new_node(const std::string& name, double start, double end);

  void edit_list(LabelList rl, Reporter& rep, Transcription& out);
  void run(const EditCmd& cmd, bool first, List*& ll, int& clev, Reporter& rep);
  int change(List& ll, const EditCmd& cmd);
  void find(const List& ll, const EditCmd& cmd);
  int replace(List& ll, const EditCmd& cmd);
  int remove(List& ll, const EditCmd& cmd);
  int merge(List& ll, const EditCmd& cmd);
  void sort(List& ll);
  int fill_gaps(List& ll, const std::string& fill);
  int insert_sil(List& ll, const EditCmd& cmd);
  int expand(List& ll);
  int triphonise(List& ll, bool left, bool right, const std::string* st, const std::string* en);
  void delete_level(int lev);
  List* level(int n);  // HTK's VGetLabelList: level n with the top-level swap

  const EditScript& script_;
  LabelEditOptions opt_;
  std::vector<int> find_counts_;
  Counts counts_;
  bool tri_strip_ = false;
  // Per list being edited.
  std::vector<Node> pool_;
  std::vector<List> levels_;
  int top_ = 1;
  size_t max_aux_ = 0;
  // The list as it was when the current run of CH commands began.
  std::optional<std::vector<std::string>> change_base_;
};

}  // namespace ghtk
