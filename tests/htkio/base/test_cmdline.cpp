#include <gtest/gtest.h>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;

namespace {
ToolSpec demo_spec() {
  ToolSpec s;
  s.name = "HDemo";
  s.synopsis = "HDemo [options] file ...";
  s.unknown_switch_code = 1119;
  s.options = {{'e', "i", "N", "End at sample N", "0"},
               {'t', "f|ii", "f [i l]", "Set pruning to f [inc limit]", "inf"},
               {'o', "s", "s", "Output name", "none"},
               standard_option('I')};
  return s;
}
int code_of(const std::vector<std::string>& argv) {
  ToolSpec s = demo_spec();
  try {
    parse_args(s, argv);
  } catch (const HtkError& e) {
    return e.code();
  }
  return 0;
}
}  // namespace

TEST(Cmdline, GroupsOptionsAndPositionals) {
  ToolSpec s = demo_spec();
  Args a = parse_args(s, {"-e", "19", "-t", "250.0", "150", "1000", "-o", "x", "-I", "m1",
                          "-I", "m2", "f1", "-e", "f2"});
  EXPECT_EQ(a.integer('e'), 19);
  EXPECT_DOUBLE_EQ(a.real('t'), 250.0);
  EXPECT_EQ(a.integer('t', 2), 1000);
  EXPECT_EQ(a.str('o'), "x");
  EXPECT_EQ(a.all('I').size(), 2u);
  // Options end at the first positional word.
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"f1", "-e", "f2"}));
}

TEST(Cmdline, OptionalArgumentsTakenOnlyWhenTyped) {
  ToolSpec s = demo_spec();
  Args a = parse_args(s, {"-t", "250", "hmmlist"});
  EXPECT_EQ(a.last('t')->values.size(), 1u);
  EXPECT_EQ(a.positional().size(), 1u);
}

TEST(Cmdline, NegativeNumbersAreValues) {
  ToolSpec s = demo_spec();
  Args a = parse_args(s, {"-e", "-5", "f"});
  EXPECT_EQ(a.integer('e'), -5);
}

TEST(Cmdline, Errors) {
  EXPECT_EQ(code_of({"-q", "f"}), 1119);      // unknown switch, the tool's code
  EXPECT_EQ(code_of({"-e"}), 5020);           // argument missing
  EXPECT_EQ(code_of({"-e", "x", "f"}), 5021); // wrong type
  // InitShell's failures end in the tool's own frame, as HTK's: 1119 - 19.
  EXPECT_EQ(code_of({"-C", "/no/such/cfg", "f"}), 1100);
  EXPECT_EQ(code_of({"-S", "/no/such/scp"}), 1100);
}

TEST(Cmdline, ScriptWordsFollowCommandLine) {
  test::TempDir d;
  test::spit(d / "list.scp", "a.usr\n'b c.usr'\n");
  ToolSpec s = demo_spec();
  Args a = parse_args(s, {"-S", d / "list.scp", "first"});
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"first", "a.usr", "b c.usr"}));
}

TEST(Cmdline, ConfigAndTrace) {
  test::TempDir d;
  test::spit(d / "cfg", "TARGETKIND = USER\n");
  ToolSpec s = demo_spec();
  Args a = parse_args(s, {"-C", d / "cfg", "-T", "3", "f"});
  EXPECT_EQ(a.config().get_string("", "TARGETKIND").value(), "USER");
  EXPECT_EQ(a.trace(), 3);
}

TEST(Cmdline, UsageLayout) {
  std::string u = usage_text(demo_spec());
  EXPECT_NE(u.find("\nUSAGE: HDemo [options] file ...\n\n"), std::string::npos);
  EXPECT_NE(u.find(" -e N    End at sample N                      0\n"), std::string::npos) << u;
  EXPECT_NE(u.find(" -A      Print command line arguments         off\n"), std::string::npos);
  EXPECT_NE(u.find(" -C cf   Set config file to cf                default\n"), std::string::npos);
}

// As HTK's exit(code): the shell sees the error number modulo 256, never 0.
TEST(Cmdline, ExitStatusIsHtksErrorNumberModulo256) {
  EXPECT_EQ(exit_status(5020), 5020 % 256);
  EXPECT_EQ(exit_status(3219), 147);
  EXPECT_EQ(exit_status(7680), 1);  // 30 * 256: HTK would report success
  // HTK 3.4.1's chain and exit status for a missing config file.
  test::RunResult r = test::run(test::tool("HList") + " -C nosuch.cfg x.usr");
  EXPECT_EQ(r.err,
            "  ERROR [+5010]  InitSource: Cannot open source file nosuch.cfg\n"
            "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
            "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
            "  ERROR [+1100]  HList: InitShell failed\n"
            " FATAL ERROR - Terminating program HList\n");
  EXPECT_EQ(r.status, 76);
  r = test::run(test::tool("HVite") + " -S nosuch.scp d l");
  EXPECT_NE(r.err.find("  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
                       "  ERROR [+3200]  HVite: InitShell failed\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.status, 3200 % 256);
}
