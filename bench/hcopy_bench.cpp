// Benchmark (not a test): HCopy coding WAV files to MFCC_0_D_A (16 kHz,
// 25 ms Hamming window every 10 ms, 26 channels, 12 cepstra + c0, deltas and
// accelerations), the HTK Book's front end. Synthesises a corpus of
// speech-like WAV files (voiced harmonics under moving formants, noise,
// pauses), runs our HCopy on it with -N 1 and -N 2 and, with --htk, HTK
// 3.4.1's HCopy on the same files, and prints frames per second of CPU time
// (per core) and of wall time, the ratio to HTK, and whether the outputs
// are byte-identical. Each figure is the best of --reps runs.
//
//   hcopy_bench [--files N] [--seconds S] [--reps R] [--keep DIR]
//               [--htk /path/to/HTK/HCopy] [--ours /path/to/HCopy]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "htkio/base/files.h"
#include "htkio/base/strings.h"

using namespace ghtk;

namespace {

void put_le(std::string& s, uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}

std::string wav_bytes(const std::vector<int16_t>& x, int rate) {
  std::string s = "RIFF";
  put_le(s, 36 + 2 * x.size(), 4);
  s += "WAVEfmt ";
  put_le(s, 16, 4);
  put_le(s, 1, 2);
  put_le(s, 1, 2);
  put_le(s, rate, 4);
  put_le(s, 2 * rate, 4);
  put_le(s, 2, 2);
  put_le(s, 16, 2);
  s += "data";
  put_le(s, 2 * x.size(), 4);
  for (int16_t v : x) put_le(s, uint16_t(v), 2);
  return s;
}

// Syllables of a voiced source (harmonics of a gliding pitch, shaped by two
// moving formant resonances) with noise bursts and short pauses.
std::vector<int16_t> speech_like(double seconds, int rate, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<int16_t> x(size_t(seconds * rate));
  double phase = 0.0;
  size_t i = 0;
  while (i < x.size()) {
    const size_t len = size_t((0.12 + 0.25 * u(rng)) * rate);
    const double f0 = 90 + 150 * u(rng), f1 = 300 + 600 * u(rng), f2 = 900 + 1800 * u(rng);
    const bool voiced = u(rng) < 0.8, pause = u(rng) < 0.15;
    for (size_t k = 0; k < len && i < x.size(); ++k, ++i) {
      const double t = double(k) / len, env = std::sin(M_PI * t);
      double v = 0.0;
      if (!pause && voiced) {
        const double f = f0 * (1.0 + 0.2 * t);
        phase += 2 * M_PI * f / rate;
        for (int h = 1; h * f < rate / 2 && h <= 40; ++h) {
          const double fh = h * f;
          const double a = 1.0 / (1.0 + std::pow((fh - f1) / 150.0, 2)) +
                           0.5 / (1.0 + std::pow((fh - f2 * (1 + 0.1 * t)) / 200.0, 2));
          v += a * std::sin(h * phase);
        }
        v *= 4000.0 * env;
      } else if (!pause) {
        v = 1500.0 * env * g(rng);
      }
      v += 30.0 * g(rng);
      x[i] = int16_t(std::max(-32768.0, std::min(32767.0, v)));
    }
  }
  return x;
}

double child_cpu_seconds() {
  rusage r{};
  getrusage(RUSAGE_CHILDREN, &r);
  return r.ru_utime.tv_sec + r.ru_stime.tv_sec + 1e-6 * (r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

struct Timing {
  double cpu = 0, wall = 0;
  bool ok = false;
};

Timing timed(const std::string& cmd) {
  Timing t;
  const double c0 = child_cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  t.ok = std::system((cmd + " > /dev/null").c_str()) == 0;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  t.cpu = child_cpu_seconds() - c0;
  return t;
}

std::string arg_after(int argc, char** argv, const char* name, const std::string& dflt) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == name) return argv[i + 1];
  return dflt;
}

}  // namespace

int main(int argc, char** argv) {
  const int n_files = std::atoi(arg_after(argc, argv, "--files", "150").c_str());
  const double seconds = std::atof(arg_after(argc, argv, "--seconds", "3").c_str());
  const int reps = std::max(1, std::atoi(arg_after(argc, argv, "--reps", "3").c_str()));
  const std::string htk = arg_after(argc, argv, "--htk", "");
  const std::string self = argv[0];
  const std::string ours =
      arg_after(argc, argv, "--ours", self.substr(0, self.rfind('/') + 1) + "../bin/HCopy");
  std::string dir = arg_after(argc, argv, "--keep", "");
  const bool keep = !dir.empty();
  if (!keep) {
    char tmpl[] = "/tmp/hcopy_bench_XXXXXX";
    dir = mkdtemp(tmpl);
  }
  std::system(("mkdir -p " + dir + "/wav " + dir + "/ours1 " + dir + "/ours2 " + dir + "/htk").c_str());
  write_file_atomic(dir + "/config",
                    "SOURCEFORMAT = WAV\nTARGETKIND = MFCC_0_D_A\nTARGETRATE = 100000.0\n"
                    "WINDOWSIZE = 250000.0\nUSEHAMMING = T\nPREEMCOEF = 0.97\nNUMCHANS = 26\n"
                    "CEPLIFTER = 22\nNUMCEPS = 12\nENORMALISE = F\n");
  std::mt19937 rng(7);
  long frames = 0;
  std::string scp[3];
  const char* outs[3] = {"ours1", "ours2", "htk"};
  for (int f = 0; f < n_files; ++f) {
    const std::vector<int16_t> x = speech_like(seconds * (0.6 + 0.8 * (f % 5) / 4.0), 16000, rng);
    const std::string name = strf("s%04d", f);
    write_file_atomic(dir + "/wav/" + name + ".wav", wav_bytes(x, 16000));
    frames += x.size() >= 400 ? long((x.size() - 400) / 160 + 1) : 0;
    for (int k = 0; k < 3; ++k)
      scp[k] += dir + "/wav/" + name + ".wav " + dir + "/" + outs[k] + "/" + name + ".mfc\n";
  }
  for (int k = 0; k < 3; ++k) write_file_atomic(dir + "/" + outs[k] + ".scp", scp[k]);
  std::printf("corpus: %d WAV files, 16 kHz, %ld frames (%.0f s of audio), in %s\n", n_files,
              frames, frames / 100.0, dir.c_str());
  auto report = [&](const char* label, const Timing& t) {
    std::printf("%-24s %7.3f s CPU %9.0f frames/s per core | %7.3f s wall %9.0f frames/s%s\n",
                label, t.cpu, frames / t.cpu, t.wall, frames / t.wall, t.ok ? "" : "  [FAILED]");
  };
  // Each run writes into an emptied folder; the runs alternate, and the
  // best of `reps` counts (the machine may be shared).
  const std::string cfg = " -C " + dir + "/config -S ";
  const std::string cmds[3] = {ours + cfg + dir + "/ours1.scp", ours + " -N 2" + cfg + dir + "/ours2.scp",
                               htk.empty() ? "" : htk + cfg + dir + "/htk.scp"};
  Timing best[3];
  for (int rep = 0; rep < reps; ++rep)
    for (int k = 0; k < 3; ++k) {
      if (cmds[k].empty()) continue;
      std::system(("rm -rf " + dir + "/" + outs[k] + " && mkdir " + dir + "/" + outs[k]).c_str());
      const Timing t = timed(cmds[k]);
      if (rep == 0 || t.cpu < best[k].cpu) best[k].cpu = t.cpu;
      if (rep == 0 || t.wall < best[k].wall) best[k].wall = t.wall;
      best[k].ok = t.ok && (rep == 0 || best[k].ok);
    }
  std::printf("best of %d runs each:\n", reps);
  report("GraspHTK HCopy -N 1", best[0]);
  report("GraspHTK HCopy -N 2", best[1]);
  const bool same_j = std::system(("diff -r -q " + dir + "/ours1 " + dir + "/ours2 > /dev/null").c_str()) == 0;
  std::printf("-N 2: %.2fx the -N 1 wall speed; outputs %s\n", best[0].wall / best[1].wall,
              same_j ? "byte-identical" : "DIFFER");
  if (!htk.empty()) {
    report("HTK 3.4.1 HCopy", best[2]);
    const bool same = std::system(("diff -r -q " + dir + "/ours1 " + dir + "/htk > /dev/null").c_str()) == 0;
    std::printf("GraspHTK / HTK, frames per CPU second: %.2fx (one core); -N 2 wall: %.2fx; "
                "outputs %s\n",
                best[2].cpu / best[0].cpu, best[2].wall / best[1].wall,
                same ? "byte-identical to HTK's" : "DIFFER from HTK's");
  }
  if (!keep) std::system(("rm -rf " + dir).c_str());
  return 0;
}
