// HQuant's codebooks, HCopy's VQ files (SAVEASVQ) and HList's listings of
// _V and DISCRETE data against HTK 3.4.1 (tests/golden/hquant): every
// codebook and file byte for byte (linear and tree, 1 and 3 streams,
// Euclidean, diagonal and full covariance, -g, -w, -l) and HTK's errors.
#include <gtest/gtest.h>

#include "tests/support/testing.h"
#include "tests/tools/golden_runs.h"

using namespace ghtk::test;

TEST(HQuant, OutputsMatchHtk) { expect_golden_outputs("hquant"); }

TEST(HQuant, ErrorsAsHtk) { expect_golden_errors("hquant"); }

// A codebook size HQuant was asked to build is what it writes: the header
// counts each stream's nodes (2N-1 for a tree) and the symbols run 1..N.
TEST(HQuant, TreeCodebookHasTwoNMinusOneNodes) {
  TempDir d;
  copy_inputs("hquant", d);
  const RunResult r = run("HQuant -C config -t -n 1 4 -T 1 t.cb tr1.mfc", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "Tree-clustering data for stream 1 (width 26)\n[7] entries -> t.cb\n");
  EXPECT_EQ(slurp(d / "t.cb").substr(0, 16), "326 1 5 7 1 26 \n");
}

// HTK's 6111; the reason the system gives is added (GraspHTK's file writer).
TEST(HQuant, UnwritableTableFailsWith6111) {
  TempDir d;
  copy_inputs("hquant", d);
  const RunResult r = run("HQuant -C config -n 1 4 nodir/x.cb tr1.mfc", d.path());
  EXPECT_EQ(r.status, 6111 % 256);
  EXPECT_NE(r.err.find("ERROR [+6111]  StoreVQTab: cannot create file nodir/x.cb"),
            std::string::npos)
      << r.err;
}
