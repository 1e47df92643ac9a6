// HLEd's driver: read the edit script (and -d dictionary), edit each label
// file or each entry of the MLFs given as input, and write the results as
// label files or one MLF (-i), with HTK's traces, FI counts and -n list.
#pragma once
#include <string>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "transcription/editing/label_edit.h"

namespace ghtk {

struct HLEdJob {
  LabelEditOptions edit;
  LabelOptions labels;
  std::vector<std::string> mlfs;   // -I: input MLFs
  std::string script_file;
  std::vector<std::string> label_files;  // label files or MLFs to edit
  std::string dict_file;           // -d ("" = none)
  std::string out_mlf;             // -i ("" = label files)
  std::string out_dir;             // -l ("" = beside the input)
  std::string out_ext = "lab";     // -X
  std::string new_labels_file;     // -n ("" = none)
};

void run_hled(const HLEdJob& job, Reporter& rep);

}  // namespace ghtk
