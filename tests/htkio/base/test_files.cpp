// Output files: written atomically, through symbolic links, directly to
// FIFOs and devices, with the mode of the file they replace, and no
// temporary left behind when the process is stopped by a signal.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "htkio/base/files.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

int files_in(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().empty() ? 0 : 1;
  return n;
}

}  // namespace

TEST(Files, AtomicWriteReplacesOnlyOnCommit) {
  TempDir d;
  spit(d / "out", "old");
  {
    AtomicFile f(d / "out");
    f.write("new");
    EXPECT_EQ(slurp(d / "out"), "old");
    EXPECT_EQ(files_in(d.path()), 2);  // out and its temporary
  }  // destroyed without commit
  EXPECT_EQ(slurp(d / "out"), "old");
  EXPECT_EQ(files_in(d.path()), 1);
  write_file_atomic(d / "out", "new");
  EXPECT_EQ(slurp(d / "out"), "new");
  EXPECT_EQ(files_in(d.path()), 1);
}

TEST(Files, SymbolicLinksAreWrittenThrough) {
  TempDir d;
  std::filesystem::create_directory(d / "real");
  spit(d / "real/data.mlf", "old");
  std::filesystem::create_symlink("real/data.mlf", d / "link.mlf");
  write_file_atomic(d / "link.mlf", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(d / "link.mlf"));
  EXPECT_EQ(slurp(d / "real/data.mlf"), "new");
  // A dangling link creates the file it names, as fopen does.
  std::filesystem::create_symlink("real/fresh.mlf", d / "dangling.mlf");
  write_file_atomic(d / "dangling.mlf", "made");
  EXPECT_EQ(slurp(d / "real/fresh.mlf"), "made");
}

TEST(Files, FifosAndDevicesAreWrittenDirectly) {
  TempDir d;
  ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(d / "pipe"); });
  write_file_atomic(d / "pipe", "through the pipe");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  struct stat st;
  ASSERT_EQ(::stat((d / "pipe").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_NO_THROW(write_file_atomic("/dev/null", "discarded"));
}

TEST(Files, ReplacedFileKeepsItsMode) {
  TempDir d;
  spit(d / "out", "old");
  ::chmod((d / "out").c_str(), 0640);
  write_file_atomic(d / "out", "new");
  struct stat st;
  ASSERT_EQ(::stat((d / "out").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(Files, NoTemporaryLeftWhenStoppedBySignal) {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    TempDir d;
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      AtomicFile f(d / "out");
      f.write("half of it");
      ::raise(sig);
      ::_exit(0);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status)) << sig;
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(files_in(d.path()), 0) << "signal " << sig;
  }
}

TEST(Files, UnwritableDirectoryIsTheCallersError) {
  HtkError e = expect_htk_error([] { write_file_atomic("/nonexistent/dir/out", "x", 7011); });
  EXPECT_EQ(e.code(), 7011);
  EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/out"), std::string::npos);
}
