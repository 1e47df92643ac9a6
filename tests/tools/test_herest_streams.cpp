// HERest and HVite with several data streams, against HTK 3.4.1 on
// HTKDemo's data (tests/golden/streams): three streams of widths 12 12 2
// (MFCC_E_D with the energies in a stream of their own), two components per
// stream, stream weights; one iteration, and one with -r (two data files).
#include <gtest/gtest.h>

#include <string>

#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

std::string streams(const std::string& rel) { return source("tests/golden/streams/" + rel); }

// A scratch directory with the inputs as `in` and the output directories.
void setup(const TempDir& d) {
  run("ln -s " + streams("in") + " in && mkdir -p out/herest out/herest_r out/hvite", d.path());
}

// The lines of HTK's log, but the one naming the output directory.
void expect_log_lines(const std::string& htk_log, const std::string& ours) {
  std::size_t at = 0;
  while (at < htk_log.size()) {
    const std::size_t end = htk_log.find('\n', at);
    const std::string line = htk_log.substr(at, end - at + 1);
    at = end + 1;
    if (line.find("Saving hmm's") != std::string::npos) continue;
    EXPECT_NE(ours.find(line), std::string::npos) << line << "--- ours:\n" << ours;
  }
}

void expect_models_as_htk(const TempDir& d, const std::string& dir) {
  HmmSet ours = load_mmf(d / ("out/" + dir + "/streams.mmf"), streams("in/models.lst"));
  HmmSet htk = load_mmf(streams("htk/" + dir + "/streams.mmf"), streams("in/models.lst"));
  double worst = 0;
  EXPECT_EQ(compare_sets(ours, htk, 1e-4, 1e-6, &worst), 0);
  std::printf("%s worst relative difference %.3g\n", dir.c_str(), worst);
}

}  // namespace

TEST(HERestStreams, OneIterationAsHtk) {
  TempDir d;
  setup(d);
  RunResult r = run(tool("HERest") +
                        " -T 1 -C in/config -w 3 -v 0.05 -u tmvw -t 2000.0 -L in -s out/herest/stats"
                        " -M out/herest -H in/streams.mmf in/models.lst in/tr1.mfc in/tr2.mfc "
                        "in/tr3.mfc",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_log_lines(slurp(streams("htk/herest/log")), r.out);
  expect_models_as_htk(d, "herest");
  // Stream occupations in the -s file: one column per state.
  const std::string stats = slurp(d / "out/herest/stats");
  EXPECT_NE(stats.find("   2            \"L\"   14   49.6666"), std::string::npos) << stats;
}

TEST(HERestStreams, TwoDataFilesAsHtk) {
  TempDir d;
  setup(d);
  RunResult r = run(tool("HERest") +
                        " -T 1 -C in/two.config -r -u tmvw -t 2000.0 -L in -M out/herest_r"
                        " -H in/streams.mmf -S in/pairs.scp in/models.lst",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_log_lines(slurp(streams("htk/herest_r/log")), r.out);
  expect_models_as_htk(d, "herest_r");
}

TEST(HERestStreams, OddNumberOfPairedFilesIsAnError) {
  TempDir d;
  setup(d);
  RunResult r = run(tool("HERest") +
                        " -C in/two.config -r -L in -M out/herest_r -H in/streams.mmf"
                        " in/models.lst in/tr1.mfc in/tr1.mfc in/tr2.mfc",
                    d.path());
  EXPECT_EQ(r.status, 2319 % 256);
  EXPECT_NE(r.err.find("ERROR [+2319]  HERest: Must be even num of training files"), std::string::npos)
      << r.err;
}

// HVite with HTK's re-estimated models: stream weights applied, the same
// labels and scores byte for byte.
TEST(HViteStreams, RecognitionAsHtk) {
  TempDir d;
  setup(d);
  RunResult r = run(tool("HVite") + " -T 1 -C in/config -H " + streams("htk/herest/streams.mmf") +
                        " -l out/hvite -w in/monLattice -t 300.0 -p 5.0 -s 0.0 in/dict "
                        "in/models.lst in/te1.mfc",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(slurp(d / "out/hvite/te1.rec"), slurp(streams("htk/hvite/te1.rec")));
}
