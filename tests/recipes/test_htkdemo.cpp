// HTKDemo's continuous-density configurations end to end: the tool calls
// HTK 3.4.1's runDemo made for each configuration (recorded, with its file
// copies, in tests/golden/htkdemo/CONFIG/commands) are run again with our
// tools first on PATH, on a copy of the demo's files, and each HResults
// printout (training set, then test set) must be HTK's
// (tests/golden/htkdemo/README.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "tests/support/testing.h"

using namespace ghtk;
namespace fs = std::filesystem;

namespace {
std::string golden(const std::string& rel) { return test::source("tests/golden/htkdemo/" + rel); }

// The empty directories runDemo expects.
void set_up_demo_directories(const std::string& dir) {
  for (const char* d : {"proto", "test", "hmms/hmm.0", "hmms/hmm.1", "hmms/hmm.2", "hmms/tmp", "accs/hmm.2"})
    fs::create_directories(fs::path(dir) / d);
}

void set_up_demo(const std::string& dir) {
  fs::copy(golden("demo"), dir, fs::copy_options::recursive);
  set_up_demo_directories(dir);
}

// MakeProtoHMMSet's output for a prototype config, as HTK's demo made it.
void copy_prototypes(const std::string& pcf, const std::string& dir) {
  for (const auto& f : fs::directory_iterator(golden("proto/" + pcf)))
    fs::copy_file(f.path(), fs::path(dir) / "proto" / f.path().filename(),
                  fs::copy_options::overwrite_existing);
}

class HtkDemo : public ::testing::TestWithParam<const char*> {};

TEST_P(HtkDemo, GivesHtkResults) {
  const std::string config = GetParam();
  test::TempDir dir;
  set_up_demo(dir.path());
  std::istringstream commands(test::slurp(golden(config + "/commands")));
  const char* results[] = {"train.res", "test.res"};
  int scored = 0;
  for (std::string line; std::getline(commands, line);) {
    if (line.rfind("proto ", 0) == 0) {
      copy_prototypes(line.substr(6), dir.path());
      continue;
    }
    auto r = test::run(line, dir.path());
    ASSERT_EQ(r.status, 0) << line << "\n" << r.out << r.err;
    if (line.rfind("HResults ", 0) != 0) continue;
    ASSERT_LT(scored, 2) << line;
    EXPECT_EQ(test::without_date(r.out), test::without_date(test::slurp(golden(config + "/" + results[scored]))))
        << config << ": " << results[scored];
    ++scored;
  }
  EXPECT_EQ(scored, 2);
}

// With GHTK_HTKDEMO naming a copy of HTK's HTKDemo, its own runDemo runs
// unchanged (perl, questions answered as above) with our tools first on
// PATH, and prints HTK's two WORD lines.
std::string word_line(const std::string& hresults) {
  auto at = hresults.find("WORD:");
  return hresults.substr(at, hresults.find('\n', at) - at);
}

TEST_P(HtkDemo, RunDemoUnchangedGivesHtkResults) {
  const char* demo = std::getenv("GHTK_HTKDEMO");
  if (!demo) GTEST_SKIP() << "GHTK_HTKDEMO is not set";
  const std::string config = GetParam();
  test::TempDir tmp;
  const std::string dir = tmp / "HTKDemo";  // runDemo checks its directory's name
  fs::copy(demo, dir, fs::copy_options::recursive);
  set_up_demo_directories(dir);
  auto r = test::run("(printf 'n\\n'; yes y) | perl runDemo configs/" + config + ".dcf", dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  for (const char* res : {"train.res", "test.res"}) {
    const std::string line = word_line(test::slurp(golden(config + "/" + res)));
    EXPECT_NE(r.out.find(line), std::string::npos) << config << ": " << line;
  }
}

INSTANTIATE_TEST_SUITE_P(Continuous, HtkDemo,
                         ::testing::Values("monPlainM1S1", "monPlainM4S1", "monPlainM1S3", "monPlainM1S3FullCov",
                                           "monPlainM1S3HERestPell", "monSharedM1S3", "triPlainS1", "triSharedS1",
                                           "triTiedStateS1", "lbiPlainS1", "rbiPlainS1"));
}  // namespace
