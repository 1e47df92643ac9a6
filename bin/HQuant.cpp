// HQuant: build a vector quantiser codebook (VQ table) from training
// data, linear or tree structured, per stream (HTK 3.4.1 compatible).
#include <cstdio>

#include "bin/train_args.h"
#include "htkio/base/strings.h"
#include "tools/hquant.h"

using namespace ghtk;

namespace {

constexpr int kCode = 2519;

void set_metric(HQuantJob& job, VqMetric m) {
  if (job.spec.metric != VqMetric::Euclid)
    raise(kCode, "HQuant: Specify one of -d or -f, not both");
  job.spec.metric = m;
}

// The options in command-line order, as HQuant reads them (-s and -w both
// set the number of streams, the later one winning).
void read_options(const Args& a, HQuantJob& job) {
  for (const OptionValue& o : a.options()) {
    switch (o.letter) {
      case 'd': set_metric(job, VqMetric::InvDiag); break;
      case 'f': set_metric(job, VqMetric::Full); break;
      case 'g': job.spec.global_cov = true; break;
      case 't': job.spec.tree = VqTree::Binary; break;
      case 's': job.num_streams = int(htk_checked_int(o, 1, kHQuantMaxStreams)); break;
      case 'n': {
        const int s = int(htk_checked_int(o, 1, kHQuantMaxStreams, 0));
        job.sizes[s] = int(htk_checked_int(o, 1, 32768, 1));
        break;
      }
      case 'w': {
        const int s = int(htk_checked_int(o, 1, kHQuantMaxStreams, 0));
        if (job.num_streams < s) job.num_streams = s;
        job.widths_set = true;
        job.widths[s] = int(htk_checked_int(o, 1, 256, 1));
        break;
      }
      default: break;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  ToolSpec spec{"HQuant",
                "HQuant [options] vqFile trainFiles...",
                {{'d', "", "", "Use diagonal cov Mahalanobis", "Euclidean"},
                 {'f', "", "", "Use full covariance Mahalanobis", "Euclidean"},
                 {'g', "", "", "Output global covar to codebook", "off"},
                 {'l', "s", "s", "Set segment label to s", "none"},
                 {'n', "ii", "S N", "Set codebook size for stream S to N", "N=256"},
                 {'s', "i", "N", "Set number of streams to N", "1"},
                 {'t', "", "", "Create tree-stuctured codebooks", "linear"},
                 {'w', "ii", "S N", "Set width of stream S to N", "default"},
                 standard_option('F'), standard_option('G'), standard_option('I'),
                 standard_option('L'), standard_option('T'), standard_option('X')},
                kCode, ""};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    // HTK's usage when no tool argument follows the standard options.
    if (a.positional().empty() && a.options().empty()) {
      std::fputs(usage_text(a.spec()).c_str(), stdout);
      return 0;
    }
    HQuantJob job;
    read_options(a, job);
    Config& cfg = a.config();
    if (a.has('F')) cfg.set("HPARM", "SOURCEFORMAT", a.str('F'));
    job.spec.cluster.max_iter = int(cfg.int_or("HTRAIN", "MAXCLUSTITER", 10));
    job.spec.cluster.min_size = int(cfg.int_or("HTRAIN", "MINCLUSTSIZE", 3));
    r.set_trace(int(cfg.int_or("HQUANT", "TRACE", r.trace())));
    if (a.has('T')) r.set_trace(int(a.checked_int('T', 0, 077)));
    const std::vector<std::string>& pos = a.positional();
    if (pos.empty()) raise(kCode, "HQuant: Output VQ table file name expected");
    if (pos.size() < 2) raise(kCode, "HQuant: Training data file name expected");
    LabelStore labels;
    setup_labels(a, labels);
    job.vq_file = pos[0];
    job.data_files.assign(pos.begin() + 1, pos.end());
    job.config = &a.config();
    job.labels = &labels;
    job.label = a.str_or('l', "");
    run_hquant(job, r);
    return 0;
  });
}
