// HLEd's edit scripts: command words, arguments and DC definitions read
// with HTK's scanning rules.
#include <gtest/gtest.h>

#include "tests/support/testing.h"
#include "transcription/editing/edit_script.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;

TEST(EditScript, CommandWordsArgumentsAndDefinitions) {
  EditScript s = parse_edit_script(
      "# comment\nDC L a b\nDC L c\nSB sil\nWB sp\nNB x\nSO\nSP\nDELETE a b\n  R z y\nSO EX\n"
      "FI * a L\nML 3\nDL\n",
      "s.led");
  EXPECT_TRUE(s.sort_first);
  EXPECT_TRUE(s.split_levels);
  EXPECT_EQ(*s.sent_marker, "sil");
  EXPECT_EQ(s.word_bounds, std::vector<std::string>{"sp"});
  EXPECT_EQ(s.non_bounds, std::vector<std::string>{"x"});
  EXPECT_EQ(s.context("L"), std::vector<std::string>{"c"});  // newest definition wins
  ASSERT_EQ(s.cmds.size(), 7u);
  EXPECT_EQ(s.cmds[0].op, EdOp::Delete);
  EXPECT_EQ(s.cmds[0].args, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(s.cmds[1].op, EdOp::Replace);
  EXPECT_EQ(s.cmds[2].op, EdOp::Sort);  // a later SO is a command; EX on its line too
  EXPECT_EQ(s.cmds[3].op, EdOp::Expand);
  EXPECT_EQ(s.cmds[4].find_index, 0);
  EXPECT_EQ(s.cmds[5].level, 3);
  EXPECT_EQ(s.cmds[6].level, 0);
  EXPECT_EQ(expect_htk_error([&] { s.context("Q"); }).code(), 1230);
}
