// cmake --install of this build into a temporary prefix (tools, man pages,
// libraries, headers, package files), then a small
// program (consumer/) built against it twice, as users would: with
// find_package(GraspHTK) and with pkg-config; both load the golden models.
#include <gtest/gtest.h>

#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

class Install : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    prefix_ = new TempDir;
    RunResult r = run("cmake --install " + std::string(BUILD_DIR) + " --prefix " + prefix_->path());
    install_error_ = new std::string(r.status == 0 ? "" : r.out + r.err);
  }
  static void TearDownTestSuite() {
    delete prefix_;
    delete install_error_;
  }
  void SetUp() override {
#ifdef GHTK_SANITIZED
    GTEST_SKIP() << "a sanitizer build's libraries link only into sanitizer builds";
#endif
    ASSERT_EQ(*install_error_, "");
  }
  static std::string models_args() {
    return " " + golden("htk/hmm10/hmmdefs") + " " + golden("htk/models.lst");
  }
  static TempDir* prefix_;
  static std::string* install_error_;
};

TempDir* Install::prefix_ = nullptr;
std::string* Install::install_error_ = nullptr;

TEST_F(Install, PutsToolsLibrariesHeadersAndPackageInPlace) {
  for (const char* f : {"bin/HVite", "bin/HERest", "lib/libghtk_base.a", "lib/libghtk_tools.a",
                        "include/grasphtk/hmmdefs/mmf/mmf.h", "include/grasphtk/htkio/base/error.h",
                        "lib/cmake/GraspHTK/GraspHTKConfig.cmake", "lib/pkgconfig/grasphtk.pc"})
    EXPECT_EQ(run("test -f " + (*prefix_ / f)).status, 0) << f;
  const std::string page = slurp(*prefix_ / "share/man/man1/HVite.1");
  EXPECT_EQ(page.rfind(".TH HVITE 1", 0), 0u) << page.substr(0, 80);
  EXPECT_NE(page.find(".B HVite [options] VocabFile HMMList DataFiles..."), std::string::npos);
  EXPECT_NE(page.find("-N n    Use n threads (GraspHTK)"), std::string::npos);
  RunResult v = run(*prefix_ / "bin/HList" + " -V");
  EXPECT_NE(v.out.find("HTK 3.4.1 compatible"), std::string::npos) << v.out;
}

TEST_F(Install, FindPackageConsumerBuildsAndRuns) {
  TempDir b;
  RunResult c = run("cmake -S " + source("tests/packaging/consumer") + " -B . -DCMAKE_PREFIX_PATH=" +
                        prefix_->path() + " && cmake --build .",
                    b.path());
  ASSERT_EQ(c.status, 0) << c.out << c.err;
  RunResult r = run("./count_models" + models_args(), b.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "17 models, 143 emitting states\n");
}

// The README's C++ example is this program, word for word.
TEST(InstallDocs, ReadmeShowsTheConsumerProgram) {
  EXPECT_NE(slurp(source("README.md")).find("```cpp\n" +
                                              slurp(source("tests/packaging/consumer/count_models.cpp")) +
                                              "```"),
            std::string::npos);
}

TEST_F(Install, PkgConfigConsumerBuildsAndRuns) {
  TempDir b;
  RunResult c = run("PKG_CONFIG_PATH=" + prefix_->path() + "/lib/pkgconfig c++ -std=c++17 -O0 " +
                        source("tests/packaging/consumer/count_models.cpp") +
                        " $(PKG_CONFIG_PATH=" + prefix_->path() +
                        "/lib/pkgconfig pkg-config --cflags --libs grasphtk) -o count_models",
                    b.path());
  ASSERT_EQ(c.status, 0) << c.out << c.err;
  RunResult r = run("./count_models" + models_args(), b.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "17 models, 143 emitting states\n");
}

}  // namespace
