// HHEd's editing commands on a loaded HMM set, as HTK 3.4.1 applies them:
//   AT i j prob {items}  add a transition (rows renormalised)
//   RT i j {items}       remove a transition
//   MU n {items}         split mixtures up to n (MU +n: by n) by HTK's rule
//   TI name {items}      tie states, transition matrices, mixtures, means,
//                        variances into macro `name`
//   UT {items}           untie
//   CO listfile          compact identical models, write the new HMM list
//   RN id                set the <HMMSETID>
//   SH                   show the set's macros
// Trace lines (HTK's -T 1 lines of each command) go to the Reporter.
#pragma once
#include <string>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Reporter;

class HmmEditor {
 public:
  HmmEditor(HmmSet& hs, Reporter& rep) : hs_(hs), rep_(rep) {}
  // Runs every command of an edit script (text; name for messages).
  // HtkError 2650 for an unknown command or a missing blank after it.
  void run_script(const std::string& text, const std::string& name);
  // HTK's end of editing: fixes gConsts and drops macros nothing uses.
  void finish();

 private:
  void edit_trans(bool adding);
  void mix_up();
  void tie();
  void untie();
  void compact();
  void show();
  void purge_macros();
  int read_int(const char* what, int lo, int hi);
  double read_float(const char* what, double lo, double hi);
  std::string read_string(const char* what);
  void skip_space();

  HmmSet& hs_;
  Reporter& rep_;
  const std::string* text_ = nullptr;
  size_t pos_ = 0;
  int show_state_ = -1, show_stream_ = -1, show_mix_ = -1;  // HTK's ShowWhere memory
};

}  // namespace ghtk
