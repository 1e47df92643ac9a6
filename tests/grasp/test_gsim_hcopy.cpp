// The recipe's feature conversion: GSim's CSV captures through our HCopy
// with the recipe's three configs give the columns asked for, and the 33rd
// feature is the frame's maximum tactile value.
#include <gtest/gtest.h>

#include <sstream>

#include "grasp/hand.h"
#include "htkio/base/config.h"
#include "htkio/parm/parm.h"
#include "htkio/parm/parmkind.h"
#include "tests/support/testing.h"

using namespace ghtk;

namespace {
std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::istringstream in(test::slurp(path));
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream f(line);
    for (std::string v; std::getline(f, v, ',');) row.push_back(std::stod(v));
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

TEST(GSimHCopy, FeatureSetsFromCsvCaptures) {
  test::TempDir dir;
  auto r = test::run(test::tool("GSim") + " -n 1 -u 1 -s 9 c", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  auto csv = read_csv(dir / "c/csv/u1_train_001.csv");
  ASSERT_GT(csv.size(), 100u);
  ASSERT_EQ(csv[0].size(), size_t(grasp::kChannels));
  for (int dims : {33, 32, 16}) {
    std::string out = "u1_" + std::to_string(dims) + ".usr";
    r = test::run(test::tool("HCopy") + " -C " + test::source("recipes/grasp/feat") +
                      std::to_string(dims) + ".cfg c/csv/u1_train_001.csv " + out,
                  dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
    ParmSource p = read_parm_source(dir / out, Config());
    EXPECT_EQ(p.file_kind, USER) << "USER, no CRC (SAVEWITHCRC = F)";
    EXPECT_EQ(p.header.sample_period, 100000);
    ASSERT_EQ(p.dim, dims);
    ASSERT_EQ(p.obs.frames(), static_cast<int>(csv.size()));
    int tactile_hits = 0;
    for (int t = 0; t < p.obs.frames(); ++t) {
      for (int j = 0; j < std::min(dims, 32); ++j)
        ASSERT_FLOAT_EQ(p.obs.data(t, j), static_cast<float>(csv[t][j])) << t << " " << j;
      if (dims == 33) {
        double mx = *std::max_element(csv[t].begin() + 16, csv[t].end());
        ASSERT_FLOAT_EQ(p.obs.data(t, 32), static_cast<float>(mx)) << "frame " << t;
        tactile_hits += mx > 5.0;
      }
    }
    if (dims == 33) {
      EXPECT_GT(tactile_hits, 20) << "the capture has contact frames";
    }
  }
}
