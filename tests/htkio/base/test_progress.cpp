// The progress line: its text, drawn only on a terminal (a pseudo-terminal
// here), erased before a reporter prints to it, never written to a file.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "htkio/base/progress.h"
#include "htkio/base/report.h"

using namespace ghtk;

namespace {

// A pseudo-terminal: `out` writes to its terminal side, drain() reads what
// arrived.
struct Pty {
  Pty() {
    int slave = -1;
    if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return;
    ::fcntl(master, F_SETFL, O_NONBLOCK);
    out = ::fdopen(slave, "w");
  }
  ~Pty() {
    if (out) std::fclose(out);
    if (master >= 0) ::close(master);
  }
  std::string drain() {
    std::fflush(out);
    std::string s;
    char buf[4096];
    ssize_t n;
    while ((n = ::read(master, buf, sizeof buf)) > 0) s.append(buf, static_cast<size_t>(n));
    return s;
  }
  int master = -1;
  std::FILE* out = nullptr;
};

}  // namespace

TEST(Progress, TextCountsRateAndTimeLeft) {
  EXPECT_EQ(ProgressLine::format("HERest", 0, 10, 0.0, 0), "HERest: 0/10 files");
  EXPECT_EQ(ProgressLine::format("HERest", 2, 10, 4.0, 1000), "HERest: 2/10 files, 250 frames/s, 0:16 left");
  EXPECT_EQ(ProgressLine::format("HVite", 1, 3, 3000.0, 30),
            "HVite: 1/3 files, 0 frames/s, 1:40:00 left");
  EXPECT_EQ(ProgressLine::format("HCopy", 5, 5, 2.0, 500), "HCopy: 5/5 files, 250 frames/s");
}

TEST(Progress, NothingWrittenWhereTheStreamIsNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine p("HERest", 2, {}, f);
    EXPECT_FALSE(p.shown());
    p.file_done(100);
    p.file_done(100);
  }
  EXPECT_EQ(std::ftell(f), 0L);
  std::fclose(f);
}

TEST(Progress, DrawnOnATerminalAndErasedBeforeAReporterPrints) {
  Pty pty;
  ASSERT_NE(pty.out, nullptr) << "no pseudo-terminal";
  ::unsetenv("GHTK_PROGRESS");
  Reporter rep("HVite", pty.out);
  {
    ProgressLine p("HVite", 2, {&rep}, pty.out);
    ASSERT_TRUE(p.shown());
    p.file_done(100);
    EXPECT_NE(pty.drain().find("HVite: 1/2 files"), std::string::npos);
    rep.print("SENT\n");
    EXPECT_EQ(pty.drain().substr(0, 4), "\r\033[K");  // erased first
    p.file_done(100);  // the last file is always drawn
    EXPECT_NE(pty.drain().find("HVite: 2/2 files"), std::string::npos);
  }
  EXPECT_EQ(pty.drain(), "\r\033[K");  // erased at the end
  rep.print("after\n");                // detached: nothing dangles
  EXPECT_EQ(pty.drain(), "after\r\n");
}

TEST(Progress, SwitchedOffByEnvironment) {
  Pty pty;
  ASSERT_NE(pty.out, nullptr) << "no pseudo-terminal";
  ::setenv("GHTK_PROGRESS", "0", 1);
  ProgressLine p("HERest", 1, {}, pty.out);
  EXPECT_FALSE(p.shown());
  ::unsetenv("GHTK_PROGRESS");
}
