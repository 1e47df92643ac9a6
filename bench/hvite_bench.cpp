// HVite decoding speed (not a test): frames per second of the decoder
// alone, data already in memory, on
//   1. the grasp task: the golden hmm10 models (17 HMMs), the task grammar
//      grasp.slf and the golden test files (also with -n 4: token sets and
//      word lattices);
//   2. a 1000-word loop of 3-state single-Gaussian models over the same
//      frames (models made from the data with a fixed seed).
// for 1 and 2 threads (threads take whole utterances). It also writes the
// 1000-word task as HTK files into a directory so that HTK's HVite can be
// timed on the same input:
//   hvite_bench [golden_dir [out_dir [repeats]]]
#include <atomic>
#include <chrono>
#include <ctime>
#include <cstdlib>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/cmdline.h"
#include "htkio/base/config.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/labels/label.h"
#include "htkio/parm/parm.h"
#include "htkio/slf/slf.h"
#include "lattice/decoder/decode_labels.h"
#include "lattice/decoder/decoder.h"
#include "lattice/network/network.h"

using namespace ghtk;

namespace {

struct Task {
  HmmSet hs;
  std::unique_ptr<DecoderModels> models;
  Dictionary dict;
  Network net;
};

void load_task(Task& t, const std::string& mmf, const std::string& list, const std::string& dict,
               const std::string& slf) {
  add_mmf(t.hs, mmf);
  make_hmm_set(t.hs, list);
  load_hmm_set(t.hs, "", "", MmfConfig{});
  t.models = std::make_unique<DecoderModels>(t.hs);
  t.dict = Dictionary::load(dict);
  const DecoderModels* m = t.models.get();
  t.net = expand_network(read_slf(slf), t.dict, [m](const std::string& u, int* h, bool* tee) {
    int i = m->find(u);
    if (i < 0) return false;
    *h = i;
    *tee = m->hmm(i).tee;
    return true;
  });
}

// Decodes every utterance `repeats` times on `threads` threads; returns
// frames per second and the label text of the first pass.
double decode_all(const Task& t, const std::vector<Observations>& utts, int repeats, int threads,
                  std::vector<std::string>* labels, double* per_cpu,
                  const DecoderOptions& opt = DecoderOptions{}) {
  const int n = static_cast<int>(utts.size()) * repeats;
  std::atomic<int> next{0};
  std::vector<std::string> out(utts.size());
  auto work = [&] {
    Decoder dec(t.net, *t.models, opt);
    for (int i; (i = next++) < n;) {
      const Observations& o = utts[i % utts.size()];
      dec.start();
      for (int f = 0; f < o.frames(); ++f) dec.process(o.data.row(f).data());
      DecodeResult r = dec.finish();
      if (i < static_cast<int>(utts.size())) {
        Transcription tr = transcription_from_result(r, *t.models, LabelScoring{});
        out[i] = format_label_text(tr);
      }
    }
  };
  auto cpu = [] {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
  };
  double c0 = cpu();
  auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) pool.emplace_back(work);
  for (auto& th : pool) th.join();
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double cpu_secs = cpu() - c0;
  long frames = 0;
  for (const auto& o : utts) frames += o.frames();
  if (labels) *labels = out;
  // On a shared machine wall time overstates the cost; per-core speed is
  // frames per CPU second.
  *per_cpu = frames * repeats / cpu_secs;
  return frames * repeats / secs;
}

// The 1000-word loop: word wNNNN = model wNNNN, 3 emitting states whose
// means are frames drawn from the data, with the data's global variance.
void write_loop_task(const std::string& dir, const std::vector<Observations>& utts) {
  const int words = 1000, dim = utts[0].dim();
  std::mt19937 rng(12345);
  std::vector<double> mean(dim, 0.0), var(dim, 0.0);
  long n = 0;
  for (const auto& o : utts)
    for (int f = 0; f < o.frames(); ++f, ++n)
      for (int d = 0; d < dim; ++d) mean[d] += o.data(f, d);
  for (auto& m : mean) m /= n;
  for (const auto& o : utts)
    for (int f = 0; f < o.frames(); ++f)
      for (int d = 0; d < dim; ++d) var[d] += (o.data(f, d) - mean[d]) * (o.data(f, d) - mean[d]);
  for (auto& v : var) v = v / n + 1e-3;
  std::string mmf = strf("~o <STREAMINFO> 1 %d <VECSIZE> %d <NULLD><USER><DIAGC>\n", dim, dim);
  std::string list, dict;
  std::uniform_int_distribution<size_t> pick_utt(0, utts.size() - 1);
  for (int w = 0; w < words; ++w) {
    std::string name = strf("w%04d", w);
    list += name + "\n";
    dict += name + " " + name + "\n";
    mmf += "~h \"" + name + "\"\n<BEGINHMM>\n<NUMSTATES> 5\n";
    for (int s = 2; s <= 4; ++s) {
      const Observations& o = utts[pick_utt(rng)];
      int f = std::uniform_int_distribution<int>(0, o.frames() - 1)(rng);
      mmf += strf("<STATE> %d\n<MEAN> %d\n", s, dim);
      for (int d = 0; d < dim; ++d) mmf += strf(" %e", o.data(f, d));
      mmf += strf("\n<VARIANCE> %d\n", dim);
      for (int d = 0; d < dim; ++d) mmf += strf(" %e", var[d]);
      mmf += "\n";
    }
    mmf +=
        "<TRANSP> 5\n 0 1 0 0 0\n 0 0.6 0.4 0 0\n 0 0 0.6 0.4 0\n 0 0 0 0.6 0.4\n 0 0 0 0 0\n"
        "<ENDHMM>\n";
  }
  // Null nodes: 0 start -> 1 loop entry -> each word -> 2 word exit,
  // which goes back to 1 or on to 3, the end.
  std::string slf = strf("VERSION=1.0\nN=%d L=%d\n", words + 4, 2 * words + 3);
  slf += "I=0 W=!NULL\nI=1 W=!NULL\nI=2 W=!NULL\nI=3 W=!NULL\n";
  for (int w = 0; w < words; ++w) slf += strf("I=%d W=w%04d\n", w + 4, w);
  int j = 0;
  for (int w = 0; w < words; ++w) slf += strf("J=%d S=1 E=%d\n", j++, w + 4);
  for (int w = 0; w < words; ++w) slf += strf("J=%d S=%d E=2\n", j++, w + 4);
  slf += strf("J=%d S=0 E=1\nJ=%d S=2 E=1\nJ=%d S=2 E=3\n", j, j + 1, j + 2);
  write_file_atomic(dir + "/loop.mmf", mmf);
  write_file_atomic(dir + "/loop.lst", list);
  write_file_atomic(dir + "/loop.dict", dict);
  write_file_atomic(dir + "/loop.slf", slf);
}

}  // namespace

int main(int argc, char** argv) {
  std::string golden = argc > 1 ? argv[1] : "tests/golden/grasp";
  std::string dir = argc > 2 ? argv[2] : "/tmp/hvite_bench";
  int repeats = argc > 3 ? std::atoi(argv[3]) : 20;
  std::system(("mkdir -p " + dir).c_str());
  Config cfg;
  cfg.set("", "TARGETKIND", "USER");
  std::vector<Observations> utts;
  for (const auto& f : read_script_file(golden + "/htk/test.scp"))
    utts.push_back(read_observations(golden + "/" + f.substr(f.find("corpus/")), cfg));

  Task grasp;
  std::string h = golden + "/htk/";
  load_task(grasp, h + "hmm10/hmmdefs", h + "models.lst", h + "dict", h + "grasp.slf");
  std::vector<std::string> labels;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("grasp task (%d nodes / %d links)\n", grasp.net.num_nodes(), grasp.net.num_links());
  for (int th : {1, 2}) {
    double cpu_fps = 0;
    double fps = decode_all(grasp, utts, repeats, th, &labels, &cpu_fps);
    std::printf("  %d thread%s: %10.0f frames/s wall, %10.0f frames per CPU second (%.0fx real "
                "time per core at 100 Hz)\n",
                th, th > 1 ? "s" : "", fps, cpu_fps, cpu_fps / 100.0);
  }
  std::string rec = read_file(h + "rec.mlf");
  bool same = true;
  for (const auto& l : labels) same = same && rec.find(l) != std::string::npos;
  std::printf("  labels identical to HTK's rec.mlf: %s\n", same ? "yes" : "NO");
  // N-best: HVite -n 4 (four tokens per state, word lattices kept).
  DecoderOptions nbest;
  nbest.n_toks = 4;
  for (int th : {1, 2}) {
    double cpu_fps = 0;
    double fps = decode_all(grasp, utts, std::max(1, repeats / 4), th, nullptr, &cpu_fps, nbest);
    std::printf("  -n 4, %d thread%s: %10.0f frames/s wall, %10.0f frames per CPU second\n", th,
                th > 1 ? "s" : "", fps, cpu_fps);
  }

  write_loop_task(dir, utts);
  Task loop;
  load_task(loop, dir + "/loop.mmf", dir + "/loop.lst", dir + "/loop.dict", dir + "/loop.slf");
  std::printf("1000-word loop (%d nodes / %d links)\n", loop.net.num_nodes(),
              loop.net.num_links());
  int loop_repeats = std::max(1, repeats / 10);
  for (int th : {1, 2}) {
    double cpu_fps = 0;
    double fps = decode_all(loop, utts, loop_repeats, th, nullptr, &cpu_fps);
    std::printf("  %d thread%s: %10.0f frames/s wall, %10.0f frames per CPU second\n", th,
                th > 1 ? "s" : "", fps, cpu_fps);
  }
  std::printf("HTK on the same loop task, from a directory where corpus/ links to %s/corpus:\n"
              "  HVite -C %s/htk/config -H %s/loop.mmf -w %s/loop.slf -S %s/htk/test.scp -i out.mlf "
              "%s/loop.dict %s/loop.lst\n",
              golden.c_str(), golden.c_str(), dir.c_str(), dir.c_str(), golden.c_str(), dir.c_str(),
              dir.c_str());
  return 0;
}
