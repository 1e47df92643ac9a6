#include <gtest/gtest.h>

#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;

TEST(Config, TypesValuesAsHtk) {
  Config c;
  c.load_text("TARGETKIND = USER\nHPARM: SAVEWITHCRC = F\n# comment\nfoo=\"a b\"\n"
              "n = 12\nx = 0.5\nb2 = TRUE\n", "cfg");
  EXPECT_EQ(c.get_string("", "TARGETKIND").value(), "USER");
  EXPECT_EQ(c.get_bool("HPARM", "SAVEWITHCRC").value(), false);
  EXPECT_FALSE(c.get_bool("", "SAVEWITHCRC").has_value());  // qualified only
  EXPECT_EQ(c.get_string("X", "FOO").value(), "a b");       // global seen by any module
  EXPECT_EQ(c.get_int("", "N").value(), 12);
  EXPECT_DOUBLE_EQ(c.get_float("", "N").value(), 12.0);
  EXPECT_DOUBLE_EQ(c.get_float("", "X").value(), 0.5);
  EXPECT_TRUE(c.get_bool("", "B2").value());
}

TEST(Config, ModuleEntryBeatsGlobal) {
  Config c;
  c.load_text("HPARM: TARGETKIND = MFCC\nTARGETKIND = USER\n", "cfg");
  EXPECT_EQ(c.get_string("HPARM", "TARGETKIND").value(), "MFCC");
  EXPECT_EQ(c.get_string("HLABEL", "TARGETKIND").value(), "USER");
}

TEST(Config, LaterValueReplacesEarlier) {
  Config c;
  c.load_text("A = 1\nA = 2\n", "cfg");
  EXPECT_EQ(c.get_int("", "A").value(), 2);
  EXPECT_EQ(c.entries().size(), 1u);
}

TEST(Config, PrintMatchesHtkLayout) {
  // HTK 3.4.1: HList -D -C cfg with this cfg printed exactly this.
  Config c;
  c.load_text("TARGETKIND = USER\nHPARM: SAVEWITHCRC = F\n# c\nfoo=\"a b\"\n", "cfg");
  EXPECT_EQ(c.print(),
            "\nHTK Configuration Parameters[3]\n"
            "  Module/Tool     Parameter                  Value\n"
            "#                 FOO                          a b\n"
            "# HPARM           SAVEWITHCRC                FALSE\n"
            "#                 TARGETKIND                  USER\n\n");
}

TEST(Config, WrongTypeIsError5072) {
  Config c;
  c.load_text("SAVEWITHCRC = yes\n", "cfg");
  try {
    c.get_bool("", "SAVEWITHCRC");
    FAIL();
  } catch (const HtkError& e) {
    EXPECT_EQ(e.code(), 5072);
  }
}

TEST(Config, MissingEqualsNamesLine) {
  Config c;
  try {
    c.load_text("A = 1\nB 2\n", "my.cfg");
    FAIL();
  } catch (const HtkError& e) {
    EXPECT_EQ(e.code(), 5050);
    EXPECT_NE(std::string(e.what()).find("line 2 in my.cfg"), std::string::npos) << e.what();
  }
}

TEST(Config, MissingFileIs5010) {
  Config c;
  try {
    c.load_file("/nonexistent/cfg");
    FAIL();
  } catch (const HtkError& e) {
    EXPECT_EQ(e.code(), 5010);
  }
}

TEST(Config, IncludeReadsRelativeFile) {
  test::TempDir d;
  test::spit(d / "inner", "INNER = 7\n");
  test::spit(d / "outer", "#include \"inner\"\nOUTER = 1\n");
  Config c;
  c.load_file(d / "outer");
  EXPECT_EQ(c.get_int("", "INNER").value(), 7);
  EXPECT_EQ(c.get_int("", "OUTER").value(), 1);
}

TEST(Config, LookupMarksEntrySeenInListing) {
  Config c;
  c.load_text("TARGETKIND = USER\nFOO = 1\n", "cfg");
  c.get_string("HPARM", "TARGETKIND");
  EXPECT_EQ(c.print(),
            "\nHTK Configuration Parameters[2]\n"
            "  Module/Tool     Parameter                  Value\n"
            "#                 FOO                            1\n"  // as HTK prints it
            "                  TARGETKIND                  USER\n\n");
}

TEST(Config, ToolListsConfigAtStartAndExit) {
  // HTK 3.4.1 HList -D prints the listing before and after its work; at
  // exit the entries it read have lost their '#'.
  test::TempDir d;
  test::spit(d / "cfg", "TARGETKIND = USER\nfoo = \"a b\"\n");
  auto r = test::run(test::tool("HList") + " -D -C cfg -e 0 " +
                         test::golden("corpus/data/u1_train_005.usr"),
                     d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("#                 TARGETKIND                  USER\n"), r.out.find("TARGETKIND") - 18);
  EXPECT_NE(r.out.rfind("                  TARGETKIND                  USER\n"), std::string::npos);
  EXPECT_NE(r.out.rfind("#                 FOO                          a b\n"), r.out.find("FOO") - 18);
}
