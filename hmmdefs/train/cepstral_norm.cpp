#include "hmmdefs/train/cepstral_norm.h"

#include <map>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/labels/label.h"
#include "htkio/parm/parm.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

struct SpeakerAcc {
  std::vector<float> sum, sq;
  int frames = 0;
};

const char* banner(const std::string& flags) {
  if (flags == "m") return "Comptuting side based cepstral mean";
  if (flags == "v") return "Computing side based cepstral variance normaliser";
  if (flags == "mv") return "Comptuting side based cepstral mean & variance normaliser";
  if (flags == "nv") return "Comptuting side based frame number & variance normaliser";
  if (flags == "nmv")
    return "Comptuting side based frame number & cepstral mean & variance normaliser";
  return nullptr;
}

std::string format_cmv(const SpeakerAcc& a, const std::string& kind, const std::string& flags) {
  std::string out = "<CEPSNORM> <" + kind + ">";
  if (flags.find('n') != std::string::npos) out += strf("\n<NFRAMES> %d", a.frames);
  const int d = int(a.sum.size());
  const float n = float(a.frames);
  std::vector<float> mean(d), var(d);
  for (int i = 0; i < d; ++i) mean[i] = a.sum[i] / n;
  for (int i = 0; i < d; ++i) var[i] = a.sq[i] / n - mean[i] * mean[i];
  if (flags.find('m') != std::string::npos) {
    out += strf("\n<MEAN> %d\n", d);
    for (float m : mean) out += strf(" %e", double(m));
  }
  if (flags.find('v') != std::string::npos) {
    out += strf("\n<VARIANCE> %d\n", d);
    for (float v : var) out += strf(" %e", double(v));
  }
  return out + "\n";
}

}  // namespace

void run_hcompv_cmv(const CmvJob& job, Reporter& rep) {
  const char* title = banner(job.flags);
  if (!title) {
    rep.printf("\n  HCompV: ReportOutput: Unrecognisable output flag setting: %s\n",
               job.flags.c_str());
    rep.flush();
    raise(2019, strf("HCompV: ReportOutput: Unrecognisable output flag setting: %s\n",
                     job.flags.c_str()));
  }
  rep.printf("\n  HCompV: %s ......\n\n", title);
  rep.flush();
  std::map<std::string, SpeakerAcc> speakers;
  std::vector<std::string> order;  // HTK's list: newest speaker first
  std::string kind;
  int dim = 0;
  for (const std::string& f : job.data_files) {
    std::string spk;
    if (!mask_match(job.speaker_mask, f, &spk))
      raise(2039,
            strf("HCompV: AccGenUtt: speaker pattern matching failure on file: %s\n", f.c_str()));
    const Observations obs = read_observations(f, *job.config);
    if (has(obs.kind, HASZEROM) && job.flags.find('m') != std::string::npos)
      rep.warning(2021, "HCompV: AccGenUtt: qualifier _Z not appropriate when calculating means!\n");
    if (obs.dim() != dim) {
      dim = obs.dim();
      rep.printf("Target observation vector size set to %d ......\n", dim);
      rep.flush();
    }
    kind = kind_to_string(obs.kind);
    // One utterance's sums first, then added to its speaker's, as HTK.
    std::vector<float> sum(dim, 0.0f), sq(dim, 0.0f);
    for (int t = 0; t < obs.frames(); ++t)
      for (int i = 0; i < dim; ++i) {
        const float x = obs.data(t, i);
        sum[i] += x;
        sq[i] += x * x;
      }
    auto it = speakers.find(spk);
    if (it == speakers.end() || int(it->second.sum.size()) != dim) {
      if (it == speakers.end()) order.insert(order.begin(), spk);
      SpeakerAcc& a = speakers[spk];
      a.sum = sum;
      a.sq = sq;
      a.frames = obs.frames();
    } else {
      SpeakerAcc& a = it->second;
      for (int i = 0; i < dim; ++i) {
        a.sum[i] += sum[i];
        a.sq[i] += sq[i];
      }
      a.frames += obs.frames();
    }
  }
  // Every name is made (and every mask checked) before anything is written.
  std::vector<std::pair<std::string, std::string>> files;
  for (const std::string& spk : order) {
    std::string dir = job.out_dir;
    if (!job.path_mask.empty()) {
      std::string sub;
      if (!mask_match(job.path_mask, spk, &sub))
        raise(2039, strf("HCompV: ExportNMV: path pattern matching failure on speaker: %s\n",
                         spk.c_str()));
      dir = join_path(dir, sub);
    }
    files.emplace_back(join_path(dir, spk), format_cmv(speakers[spk], kind, job.flags));
  }
  for (const auto& [path, text] : files) write_file_atomic(path, text, 2011);
}

}  // namespace ghtk
