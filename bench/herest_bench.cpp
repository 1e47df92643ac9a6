// Benchmark (not a test): one HERest iteration over a synthetic grasp-like
// corpus of 10 x 112 demonstrations (33-dim USER frames at 100 Hz, 14
// grasp models and REL with 9 states, SIL with 3, an ergodic GARB with 5),
// with the recipe's options (-t 250 150 1000 -m 1). Prints frames per
// second of the accumulation on 1 and 2 threads.
//
//   herest_bench [--utts N] [--keep DIR] [--htk /path/to/HTK/HERest] [--ours /path/to/HERest]
//
// With --htk (and --ours) both tools are also run on the same files as
// whole processes, side by side, and their throughputs and peak memory
// printed, and so is the peak memory of HVite -a on the same MLF (the
// HVite beside each HERest, if there is one). Data files are streamed:
// memory does not grow with the corpus size.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/config.h"
#include "htkio/base/files.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"
#include "htkio/labels/label.h"
#include "tools/herest.h"

using namespace ghtk;

namespace {

constexpr int kDim = 33;


struct Proto {
  std::string name;
  int n;                      // emitting states
  bool ergodic;
  std::vector<double> mean;   // n x dim
};

void put_be32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}

// An HTK USER parameter file, big-endian, no CRC.
void write_parm(const std::string& path, const std::vector<float>& frames) {
  std::string s;
  const uint32_t n = static_cast<uint32_t>(frames.size() / kDim);
  put_be32(s, n);
  put_be32(s, 100000);
  s += static_cast<char>(0);
  s += static_cast<char>(kDim * 4);
  s += static_cast<char>(0);
  s += static_cast<char>(9);
  for (float f : frames) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    put_be32(s, u);
  }
  write_file_atomic(path, s);
}

std::string mmf_text(const std::vector<Proto>& protos, double var) {
  std::string t = "~o\n<STREAMINFO> 1 33\n<VECSIZE> 33<NULLD><USER><DIAGC>\n";
  for (const Proto& p : protos) {
    const int N = p.n + 2;
    t += strf("~h \"%s\"\n<BEGINHMM>\n<NUMSTATES> %d\n", p.name.c_str(), N);
    for (int j = 0; j < p.n; ++j) {
      t += strf("<STATE> %d\n<MEAN> %d\n", j + 2, kDim);
      for (int k = 0; k < kDim; ++k) t += strf(" %e", p.mean[j * kDim + k]);
      t += strf("\n<VARIANCE> %d\n", kDim);
      for (int k = 0; k < kDim; ++k) t += strf(" %e", var);
      t += "\n";
    }
    t += strf("<TRANSP> %d\n", N);
    for (int i = 1; i <= N; ++i) {
      for (int j = 1; j <= N; ++j) {
        double a = 0;
        if (p.ergodic) {
          if (i == 1 && j > 1 && j < N) a = 1.0 / p.n;
          if (i > 1 && i < N && j > 1) a = 1.0 / (p.n + 1);
        } else {
          if (i == 1 && j == 2) a = 1;
          if (i > 1 && i < N && j == i) a = 0.6;
          if (i > 1 && i < N && j == i + 1) a = 0.4;
        }
        t += strf(" %e", a);
      }
      t += "\n";
    }
    t += "<ENDHMM>\n";
  }
  return t;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct ProcessRun {
  int status = -1;
  double seconds = 0;
  long peak_kb = 0;  // the largest resident set of the command's processes
};

// Runs a shell command and measures it: wait4 gives the peak RSS of that
// child (and of what it waited for), where std::system would not.
ProcessRun run_process(const std::string& cmd) {
  ProcessRun r;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int st = 0;
  struct rusage ru {};
  if (pid > 0 && ::wait4(pid, &st, 0, &ru) == pid) {
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
    r.peak_kb = ru.ru_maxrss;
  }
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int n_utts = 1120;
  std::string keep, htk, ours;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--utts")) n_utts = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--keep")) keep = argv[i + 1];
    else if (!std::strcmp(argv[i], "--htk")) htk = argv[i + 1];
    else if (!std::strcmp(argv[i], "--ours")) ours = argv[i + 1];
  }
  std::string dir = keep;
  if (dir.empty()) {
    char tmpl[] = "/tmp/herest_bench.XXXXXX";
    dir = mkdtemp(tmpl);
  } else {
    std::system(("mkdir -p " + dir + "/data").c_str());
  }
  std::system(("mkdir -p " + dir + "/data " + dir + "/out").c_str());

  // Models: 14 grasps + REL (9 states, left-to-right), SIL (3), GARB (5, ergodic).
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const char* grasps[] = {"PoS", "PoH", "PoI", "PoE", "PoD", "Lat", "Tpd",
                          "TVI", "TVII", "PMF", "CMF", "Tip", "PE", "Add"};
  std::vector<Proto> protos;
  for (const char* g : grasps) protos.push_back({g, 9, false, {}});
  protos.push_back({"REL", 9, false, {}});
  protos.push_back({"SIL", 3, false, {}});
  protos.push_back({"GARB", 5, true, {}});
  for (Proto& p : protos) {
    p.mean.resize(p.n * kDim);
    for (double& m : p.mean) m = u01(rng);
  }
  const double sd = 0.1;
  std::string list;
  for (const Proto& p : protos) list += p.name + "\n";
  write_file_atomic(dir + "/models.lst", list);
  write_file_atomic(dir + "/config", "TARGETKIND = USER\n");

  // Corpus: SIL [GARB] grasp [GARB] REL [GARB] SIL, generated state by state.
  std::string mlf = "#!MLF!#\n", scp;
  long total_frames = 0;
  std::vector<float> frames;
  for (int u = 0; u < n_utts; ++u) {
    std::vector<int> seq = {15};
    if (u01(rng) < 0.5) seq.push_back(16);
    seq.push_back(static_cast<int>(u % 14));
    if (u01(rng) < 0.5) seq.push_back(16);
    seq.push_back(14);
    if (u01(rng) < 0.5) seq.push_back(16);
    seq.push_back(15);
    frames.clear();
    const std::string name = strf("u%04d", u);
    mlf += "\"*/" + name + ".lab\"\n";
    for (int q : seq) {
      const Proto& p = protos[q];
      const long start = static_cast<long>(frames.size() / kDim);
      int s = p.ergodic ? static_cast<int>(u01(rng) * p.n) : 0;
      for (;;) {
        // Grasps last ~0.4-1 s as in the paper's demonstrations.
        const int dur = p.ergodic ? 4 + static_cast<int>(u01(rng) * 8) : 10 + static_cast<int>(u01(rng) * 14);
        for (int f = 0; f < dur; ++f)
          for (int k = 0; k < kDim; ++k)
            frames.push_back(static_cast<float>(p.mean[s * kDim + k] + sd * gauss(rng)));
        if (p.ergodic) {
          if (u01(rng) < 1.0 / (p.n + 1)) break;
          s = static_cast<int>(u01(rng) * p.n);
        } else if (++s == p.n) {
          break;
        }
      }
      const long end = static_cast<long>(frames.size() / kDim);
      mlf += strf("%ld %ld %s\n", start * 100000, end * 100000, p.name.c_str());
    }
    mlf += ".\n";
    write_parm(dir + "/data/" + name + ".usr", frames);
    scp += dir + "/data/" + name + ".usr\n";
    total_frames += static_cast<long>(frames.size() / kDim);
  }
  write_file_atomic(dir + "/train.mlf", mlf);
  write_file_atomic(dir + "/train.scp", scp);
  std::string dict;  // each model a word, for HVite -a
  for (const Proto& p : protos) dict += p.name + " " + p.name + "\n";
  write_file_atomic(dir + "/dict", dict);
  // Initial models: the generating means moved a little, a wider variance.
  for (Proto& p : protos)
    for (double& m : p.mean) m += 0.02 * gauss(rng);
  write_file_atomic(dir + "/hmm0", mmf_text(protos, 0.02));
  std::printf("corpus: %d utterances, %ld frames, %d-dim, in %s\n", n_utts, total_frames, kDim,
              dir.c_str());

  Config cfg;
  cfg.load_file(dir + "/config");
  LabelStore labels;
  labels.add_mlf(dir + "/train.mlf");
  std::vector<std::string> files;
  for (int u = 0; u < n_utts; ++u) files.push_back(dir + strf("/data/u%04d.usr", u));
  double fps1 = 0;
  for (int threads : {1, 2}) {
    HmmSet hs = load_hmm_set({dir + "/hmm0"}, dir + "/models.lst", MmfConfig{}, nullptr);
    EmbeddedTrainerOptions o;
    o.prune = {250, 150, 1000, 10.0};
    o.min_examples = 1;
    Reporter quiet("HERest", static_cast<std::FILE*>(nullptr), 0);
    EmbeddedTrainer tr(hs, o, quiet);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    accumulate_files(tr, files, labels, cfg, threads, quiet);
    tr.update(quiet);
    const double sec = seconds_since(t0);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (threads == 1)  // CPU time is the fairer figure on a loaded machine
      std::printf("GraspHTK HERest -N 1: %.3f s CPU, %.0f frames/s of CPU\n", cpu,
                  tr.total_frames() / cpu);
    const double fps = tr.total_frames() / sec;
    if (threads == 1) fps1 = fps;
    std::printf("GraspHTK HERest -N %d: %.3f s, %.0f frames/s (avg log prob/frame %.5f)%s\n",
                threads, sec, fps, tr.total_log_prob() / tr.total_frames(),
                threads == 2 ? strf(", %.2fx the 1-thread speed", fps / fps1).c_str() : "");
  }
  auto run_tool = [&](const std::string& exe, const std::string& label) {
    const std::string cmd = exe + " -C " + dir + "/config -I " + dir + "/train.mlf -t 250 150 1000 -m 1 -S " +
                            dir + "/train.scp -H " + dir + "/hmm0 -M " + dir + "/out " + dir +
                            "/models.lst > /dev/null";
    const ProcessRun run = run_process(cmd);
    std::printf("%s (whole process): %.3f s, %.0f frames/s, peak RSS %ld KB%s\n", label.c_str(), run.seconds,
                total_frames / run.seconds, run.peak_kb, run.status ? " [FAILED]" : "");
    return total_frames / run.seconds;
  };
  // HVite -a over the same MLF (HVite beside each HERest): its peak memory.
  auto run_align = [&](const std::string& herest, const std::string& label) {
    const std::string hvite = dir_of(herest) + "HVite";
    if (!file_exists(hvite)) return;
    const std::string cmd = hvite + " -C " + dir + "/config -a -I " + dir + "/train.mlf -H " + dir + "/hmm0 -i " +
                            dir + "/out/aligned.mlf -S " + dir + "/train.scp " + dir + "/dict " + dir +
                            "/models.lst > /dev/null";
    const ProcessRun run = run_process(cmd);
    std::printf("%s -a (whole process): %.3f s, peak RSS %ld KB%s\n", label.c_str(), run.seconds, run.peak_kb,
                run.status ? " [FAILED]" : "");
  };
  if (!htk.empty()) {
    const double h = run_tool(htk, "HTK 3.4.1 HERest");
    run_align(htk, "HTK 3.4.1 HVite");
    if (!ours.empty()) {
      const double o = run_tool(ours, "GraspHTK HERest -N 1");
      run_tool(ours + " -N 2", "GraspHTK HERest -N 2");
      std::printf("speed-up over HTK (1 thread, whole process): %.2fx\n", o / h);
      run_align(ours, "GraspHTK HVite");
    }
  }
  if (keep.empty()) std::system(("rm -rf " + dir).c_str());
  return 0;
}
