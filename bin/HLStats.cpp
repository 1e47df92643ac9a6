// HLStats: label statistics over transcriptions (counts, durations, the
// labels used) and bigram language models for HBuild, as HTK 3.4.1's
// HLStats.
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tools/hlstats.h"

using namespace ghtk;

namespace {

void set_option(const OptionValue& o, HLStatsJob& job) {
  const std::string v = o.values.empty() ? "" : o.values[0];
  switch (o.letter) {
    case 'b': job.bigram_file = v; job.stats.bigram = true; break;
    case 'c': job.logical_limit = static_cast<int>(htk_checked_int(o, 0, 100000)); break;
    case 'd': job.durations = true; break;
    case 'f': job.bigram.floor = static_cast<float>(htk_checked_flt(o, 0.0, 1000.0)); break;
    case 'h': job.stats.hash_size = static_cast<int>(htk_checked_int(o, 1, 2)); break;
    case 'l': job.list_file = v; break;
    case 'o': job.backoff = true; break;
    case 'p': job.physical_limit = static_cast<int>(htk_checked_int(o, 0, 100000)); break;
    case 's':
      job.stats.enter = o.values[0];
      job.stats.exit = o.values[1];
      break;
    case 't': job.bigram.threshold = static_cast<int>(htk_checked_int(o, 0, 100)); break;
    case 'u': job.bigram.uni_floor = static_cast<float>(htk_checked_flt(o, 0.0, 1000.0)); break;
    case 'G': job.labels.source_format = label_format_from_string(v); break;
    case 'I': job.mlfs.push_back(v); break;
    default: break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ToolSpec spec;
  spec.name = "HLStats";
  spec.synopsis = "HLStats [options] hmmList labFile...";
  spec.unknown_switch_code = 1319;
  spec.options = {
      {'b', "s", "fn", "output bigram to file fn", "off"},
      {'c', "i", "N", "count num logical occs upto N", "none"},
      {'d', "", "", "compute duration statistics", "off"},
      {'f', "f", "f", "set matrix bigram floor prob f", "0.0"},
      {'h', "i", "N", "set hashsize: medium(1), large(2)", "small(0)"},
      {'l', "s", "s", "output covering list of models to s", "off"},
      {'o', "", "", "generate wsj style back-off files", "matrix"},
      {'p', "i", "N", "count num physical occs upto N", "none"},
      {'s', "ss", "s1 s2", "select start s1 and end s2 labels", "!ENTER !EXIT"},
      {'t', "i", "n", "set threshold for including bigram", "0"},
      {'u', "f", "f", "set back off unigram floor prob f", "1.0"},
      standard_option('G'),
      standard_option('I'),
      standard_option('X'),
  };
  return run_tool(argc, argv, spec, [](Args& a, Reporter& rep) {
    HLStatsJob job;
    job.labels = LabelOptions::from_config(a.config());
    job.bigram.discount = static_cast<float>(a.config().float_or("HLSTATS", "DISCOUNT", 0.5));
    if (!a.has('T')) rep.set_trace(static_cast<int>(a.config().get_int("HLSTATS", "TRACE").value_or(0)));
    for (const auto& o : a.options()) set_option(o, job);
    const auto& pos = a.positional();
    if (pos.empty()) raise(1319, "HLStats: Label list file name expected");
    if (job.bigram_file.empty() && !job.durations && job.list_file.empty() && job.logical_limit < 0 &&
        job.physical_limit < 0)
      raise(1330, "HLStats: Nothing to do!");
    job.label_list = pos[0];
    job.label_files.assign(pos.begin() + 1, pos.end());
    run_hlstats(job, rep);
    return 0;
  });
}
