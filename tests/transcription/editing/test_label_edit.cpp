// LabelEditor in process on HTK 3.4.1's cases (hled_cases.h): the cases
// whose command line only names the output MLF (and -g) are edited here
// without the tool, and the MLF written must be HTK's. Plus counts and
// warnings on a hand-checked edit.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "tests/support/testing.h"
#include "tests/transcription/editing/hled_cases.h"
#include "transcription/editing/edit_script.h"
#include "transcription/editing/label_edit.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

// -g value of a command line "[-g x] -i out.mlf", or nullopt when it has
// other options (those cases need the tool).
std::optional<LabelEditOptions> engine_options(const std::string& args) {
  std::istringstream in(args);
  LabelEditOptions o;
  for (std::string w; in >> w;) {
    if (w == "-g") {
      in >> o.min_gap;
    } else if (w == "-i") {
      in >> w;
      if (w != "out.mlf") return std::nullopt;
    } else {
      return std::nullopt;
    }
  }
  return o;
}

}  // namespace

TEST(LabelEditor, HtkCasesEditedInProcess) {
  int run = 0;
  for (const HtkCase& c : htk_cases()) {
    const auto opts = engine_options(c.args);
    if (!opts || c.expected.count("out.mlf") == 0) continue;
    ++run;
    const EditScript script = parse_edit_script(c.script, "s.led");
    LabelEditor editor(script, *opts);
    std::string log;
    Reporter rep("HLEd", &log, 0);
    TempDir d;
    MlfWriter mlf(d / "out.mlf");
    std::istringstream names(c.labels);
    for (std::string name; names >> name;)
      mlf.add(name, editor.edit(parse_label_text(c.files.at(name), name, LabelFormat::HTK), rep));
    mlf.commit();
    EXPECT_EQ(slurp(d / "out.mlf"), c.expected.at("out.mlf")) << c.name;
    EXPECT_EQ(log + editor.find_totals(), c.stdout_text) << c.name;
  }
  EXPECT_GE(run, 5);
}

TEST(LabelEditor, CountsOneEditOfEachKind) {
  const EditScript script = parse_edit_script("RE x a\nDE b\nME m c d\nCH k * e *\n", "s.led");
  LabelEditor editor(script, LabelEditOptions{});
  std::string log;
  Reporter rep("HLEd", &log, 0);
  Transcription out = editor.edit(parse_label_text("a\nb\nc\nd\ne\n", "t.lab", LabelFormat::HTK), rep);
  ASSERT_EQ(out.alternatives.size(), 1u);
  std::vector<std::string> names;
  for (const Label& l : out.alternatives[0].labels) names.push_back(l.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "m", "k"}));
  const LabelEditor::Counts& n = editor.counts();
  EXPECT_EQ(n.replaces, 1);
  EXPECT_EQ(n.deletes, 1);
  EXPECT_EQ(n.merges, 1);
  EXPECT_EQ(n.changes, 1);
  EXPECT_EQ(n.adds, 0);
}

// Each TC makes names from already expanded neighbours, three times longer
// per command; HTK overflows its 1024-byte buffer (it crashes from the
// sixth TC on ten labels), we stop with an error.
TEST(LabelEditor, ContextNamesLongerThanHtksBufferAreAnError) {
  const Transcription ten = parse_label_text("a\nb\nc\nd\ne\nf\ng\nh\ni\nj\n", "t.lab", LabelFormat::HTK);
  std::string log;
  Reporter rep("HLEd", &log, 0);
  const EditScript five = parse_edit_script("TC\nTC\nTC\nTC\nTC\n", "s.led");
  LabelEditor ok(five, LabelEditOptions{});
  // The longest name HTK 3.4.1 writes after five TCs has 481 characters.
  const Transcription edited = ok.edit(ten, rep);
  size_t longest = 0;
  for (const Label& l : edited.alternatives[0].labels) longest = std::max(longest, l.name.size());
  EXPECT_EQ(longest, 481u);
  const EditScript six = parse_edit_script("TC\nTC\nTC\nTC\nTC\nTC\n", "s.led");
  LabelEditor too_long(six, LabelEditOptions{});
  EXPECT_EQ(expect_htk_error([&] { too_long.edit(ten, rep); }).code(), 1232);
}
