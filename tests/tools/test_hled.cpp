// HLEd end to end against HTK 3.4.1: the shared cases (hled_cases.h) run
// through our HLEd, and the tool's script, option and file errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "htkio/base/strings.h"
#include "tests/support/testing.h"
#include "tests/transcription/editing/hled_cases.h"

using namespace ghtk;
using namespace ghtk::test;

TEST(HLEdTool, OutputsMatchHtk) {
  for (const HtkCase& c : htk_cases()) {
    TempDir d;
    for (const auto& [name, text] : c.files) spit(d / name, text);
    spit(d / "s.led", c.script);
    std::filesystem::create_directory(d / "out");
    auto r = run(tool("HLEd") + " " + std::string(c.args) + " s.led " + c.labels, d.path());
    EXPECT_EQ(r.status, 0) << c.name << ": " << r.err;
    EXPECT_EQ(r.out, c.stdout_text) << c.name;
    for (const auto& [name, text] : c.expected) EXPECT_EQ(slurp(d / name), text) << c.name << " " << name;
  }
}

namespace {

// Runs our HLEd on one label file "a\nb\n" with the given script text.
test::RunResult hled_on_ab(const TempDir& d, const std::string& script,
                           const std::string& opts = "") {
  spit(d / "a.lab", "a\nb\n");
  spit(d / "s.led", script);
  return run("'" + tool("HLEd") + "' " + opts + " -i out.mlf s.led a.lab", d.path());
}

std::string eleven_wb() {
  std::string s;
  for (int i = 0; i < 11; ++i) s += "WB a\n";
  return s;
}

}  // namespace

TEST(HLEdTool, ErrorsAsHtk) {
  // Each script and the error HTK 3.4.1 gives for it.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"XX a\n", "ERROR [+1230]  ReadCmd: Unknown command XX at line 1/col 4/char 3 in s.led"},
      {"DE a", "ERROR [+1230]  ReadLabId: string arg expected at line 1/col 5/char 4 in s.led"},
      {"CH a b\n", "ERROR [+1230]  ReadScript: CH must have 4 arguments"},
      {"FI a b\n", "ERROR [+1230]  ReadScript: FI must have 3 args"},
      {"LC a b\n", "ERROR [+1230]  ReadScript: LC/RC command has too many args"},
      {"TC a b c\n", "ERROR [+1230]  ReadScript: TC command has too many args"},
      {"FG\n", "ERROR [+1230]  ReadScript: FG must have 1 arg"},
      {"IS a\n", "ERROR [+1230]  ReadScript: IS must have 2 args"},
      {"ML 0\n", "ERROR [+1230]  ReadScript: ML must have 1 arg between 1 and 99"},
      {"DL x\n", "ERROR [+1230]  ReadScript: DL arg must be between 1 and 99"},
      {"DL 1 2\n", "ERROR [+1230]  ReadScript: DL can have at most 1 arg"},
      {"CH z L a *\n", "ERROR [+1230]  GetContext: Context L not defined by DC command"},
      {"ML 2\nEX\n", "ERROR [+1231]  EditFile: Cannot perform EX/FG/IS on level>1"},
      {eleven_wb(), "ERROR [+1231]  ReadScript: too many W commands"},
      {"DL\n", "ERROR [+1231]  DeleteLevel: Cannot delete last levels"},
      {"DE \"abc\n", "ERROR [+5013]  ReadString: File end within quoted string"},
  };
  for (const auto& [script, error] : cases) {
    TempDir d;
    auto r = hled_on_ab(d, script);
    EXPECT_NE(r.status, 0) << script;
    EXPECT_NE(r.err.find(error), std::string::npos) << script << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(d / "out.mlf")) << script;
  }
  TempDir d;
  auto r = hled_on_ab(d, "ML 2\nDE a\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, " WARNING [-1231]  EditLevel: Level 2 does not exist in HLEd\n");
  EXPECT_EQ(slurp(d / "out.mlf"), "#!MLF!#\n\"a.lab\"\na\nb\n.\n");  // nothing done after it
}

TEST(HLEdTool, OptionAndFileErrors) {
  TempDir d;
  auto r = hled_on_ab(d, "RE a b\n", "-g 5");
  EXPECT_NE(r.err.find("ERROR [+1219]  HLEd: Min fill gap expected (100ns units)"),
            std::string::npos);
  r = hled_on_ab(d, "EX\n", "-d nodict");
  EXPECT_NE(r.err.find("ERROR [+1213]  HLEd: ReadDict failed"), std::string::npos) << r.err;
  spit(d / "dict", "x y\n");
  r = hled_on_ab(d, "EX\n", "-d dict");
  EXPECT_NE(r.err.find("ERROR [+1232]  NumParts: Cannot find word a in dictionary"),
            std::string::npos);
  r = run("'" + tool("HLEd") + "' nosuch.led a.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+1210]"), std::string::npos);
  r = run("'" + tool("HLEd") + "' -i out.mlf s.led nosuch.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+6510]  LOpen: Unable to open label file nosuch.lab"),
            std::string::npos);
  spit(d / "lv.lab", "0 1 a A\n1 2 b B\n");
  spit(d / "so.led", "SO\nDE a\nSO\n");
  r = run("'" + tool("HLEd") + "' -i out.mlf so.led lv.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+1231]  EditFile: Cannot perform SO on multilevel"),
            std::string::npos);
  spit(d / "dl.led", "ML 2\nDL\nDL 1\n");
  r = run("'" + tool("HLEd") + "' -i out.mlf dl.led lv.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+1231]  DeleteLevel: Cannot delete final level"),
            std::string::npos);
  r = run("'" + tool("HLEd") + "' -P ESPS -i out.mlf s.led a.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+6572]  LSave: cant save to MLF in ESPS format"),
            std::string::npos);
  EXPECT_NE(r.err.find("ERROR [+1214]  EditFile: Cannot save file a.lab"), std::string::npos);
  r = run("'" + tool("HLEd") + "' -l no/such/dir s.led a.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+1214]  EditFile: Cannot save file no/such/dir/a.lab"),
            std::string::npos);
}
