// Option handling shared by the single-model trainers' mains (HCompV,
// HInit, HRest): the label options -G -I -L -X and the -H list.
#pragma once
#include <string>
#include <vector>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/labels/label.h"
#include "tools/segment_trainer.h"

namespace ghtk {

inline void setup_labels(const Args& a, LabelStore& labels) {
  labels.set_options(LabelOptions::from_config(a.config()));
  if (a.has('G')) labels.set_format(a.str('G'));
  for (const OptionValue* i : a.all('I')) labels.add_mlf(i->values[0]);
  if (a.has('L')) labels.set_label_dir(a.str('L'));
  if (a.has('X')) labels.set_label_ext(a.str('X'));
}

// Fills the inputs common to the trainers: hmmFile trainFiles... (-S
// words included), -H, -l, -M, -o, -B and the label options; no_model and
// no_data are the tool's messages when those arguments are missing.
inline void fill_train_job(const Args& a, TrainJob& job, LabelStore& labels, int code,
                           const char* no_model, const char* no_data) {
  if (a.positional().empty()) raise(code, no_model);
  if (a.positional().size() < 2) raise(code, no_data);
  setup_labels(a, labels);
  job.model_file = a.positional()[0];
  job.data_files.assign(a.positional().begin() + 1, a.positional().end());
  for (const OptionValue* h : a.all('H')) job.mmf_files.push_back(h->values[0]);
  job.config = &a.config();
  job.labels = &labels;
  job.label = a.str_or('l', "");
  job.out_dir = a.str_or('M', "");
  job.out_name = a.str_or('o', "");
  job.binary = job.binary || a.has('B');
}

}  // namespace ghtk
