#include "tools/hresults.h"

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {

void run_hresults(const HResultsJob& job, Reporter& rep) {
  LabelStore store;
  for (const std::string& m : job.mlfs) store.add_mlf(m);
  if (!job.label_dir.empty()) store.set_label_dir(job.label_dir);
  if (job.label_ext) store.set_label_ext(*job.label_ext);
  store.set_options(job.labels);
  ResultsScorer scorer(job.scoring,
                       parse_label_list(read_source_file(job.label_list, 3310, "ReadHMMList: Can't open file")), rep);
  scorer.set_ref_id(job.mlfs.empty() ? job.label_dir : job.mlfs.back());
  long count = 0;
  auto match = [&](const std::string& rec) {
    std::string lab = store.label_name_for(rec);
    Transcription hyp = store.load(rec, job.test_format);
    scorer.match(rec, lab, hyp, store.load(lab, job.ref_format));
    ++count;
  };
  for (const std::string& rec : job.rec_files) {
    if (count >= job.file_limit) break;
    if (rec.size() > 1 && rec[0] == '-' && !parse_double(rec))
      raise(3319, "HResults: recognition output file name expected");
    scorer.add_rec_id(rec);
    if (is_mlf_file(rec)) {
      size_t idx = store.num_mlfs();
      store.add_mlf(rec);
      for (const std::string& p : store.entry_patterns(idx)) {
        match(p);
        if (count >= job.file_limit) break;
      }
    } else {
      match(rec);
    }
  }
  scorer.finish(static_cast<int>(count), count >= job.file_limit);
}

}  // namespace ghtk
