// HTK dictionaries: the line format, several pronunciations, output
// symbols, probabilities, quoting, errors with file and line, and HTK's
// WriteDict layout.
#include <gtest/gtest.h>

#include <ostream>

#include "htkio/dict/dict.h"
#include "tests/support/testing.h"

using namespace ghtk;

namespace {

TEST(Dict, GoldenGraspDictionary) {
  Dictionary d = Dictionary::load(ghtk::test::golden("htk/dict"));
  EXPECT_EQ(d.num_words(), 17u);
  ASSERT_NE(d.find("PoS"), nullptr);
  EXPECT_EQ(d.find("PoS")->at(0).units, std::vector<std::string>{"PoS"});
  EXPECT_EQ(d.find("nosuch"), nullptr);
  EXPECT_EQ(d.num_prons(), 17u);
  EXPECT_EQ(d.format().substr(0, 21), "Add              Add\n");
}

TEST(Dict, OutSymsProbabilitiesQuotingVariants) {
  Dictionary d = Dictionary::parse(
      "one [ONE] 0.5 w ah n\none w oh n\nsil [] sil\n'it\\'s' ih t s\nbare\n\n  two 1 t uw\n",
      "d.dict");
  EXPECT_EQ(d.num_words(), 5u);
  EXPECT_EQ(d.num_prons(), 6u);
  const auto& one = *d.find("one");
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0].output(), "ONE");
  EXPECT_DOUBLE_EQ(one[0].prob, 0.5);
  EXPECT_EQ(one[0].units, (std::vector<std::string>{"w", "ah", "n"}));
  EXPECT_EQ(one[1].output(), "one");
  EXPECT_DOUBLE_EQ(one[1].prob, 1.0);
  EXPECT_TRUE(d.find("sil")->at(0).has_outsym);
  EXPECT_EQ(d.find("sil")->at(0).output(), "");
  ASSERT_NE(d.find("it's"), nullptr);
  EXPECT_EQ(d.find("it's")->at(0).units.size(), 3u);
  EXPECT_TRUE(d.find("bare")->at(0).units.empty());
  EXPECT_EQ(d.find("two")->at(0).units, (std::vector<std::string>{"t", "uw"}));
  EXPECT_EQ(d.words(), (std::vector<std::string>{"one", "sil", "it's", "bare", "two"}));
  EXPECT_EQ(d.units(), (std::vector<std::string>{"ah", "ih", "n", "oh", "s", "sil", "t", "uw", "w"}));
  // HTK's WriteDict: sorted words, 16-column word and outsym fields,
  // probabilities column when any is below 1, leading quote escaped.
  EXPECT_EQ(d.format(),
            "bare" + std::string(37, ' ') + "\n"
            "it's                                      ih t s\n"
            "one             [ONE]            0.500000 w ah n\n"
            "one                                       w oh n\n"
            "sil             []                        sil\n"
            "two                                       t uw\n");
}

struct BadDict {
  const char* text;
  const char* message;
  int line;
};

// Test names show the expected message, not the struct's bytes.
void PrintTo(const BadDict& b, std::ostream* os) { *os << b.message; }

class DictErrors : public ::testing::TestWithParam<BadDict> {};

TEST_P(DictErrors, NamesFileAndLine) {
  try {
    Dictionary::parse(GetParam().text, "bad.dict");
    FAIL() << GetParam().text;
  } catch (const HtkError& e) {
    std::string what = e.what();
    EXPECT_EQ(e.code(), 8050) << what;
    EXPECT_NE(what.find(GetParam().message), std::string::npos) << what;
    EXPECT_NE(what.find("bad.dict, line " + std::to_string(GetParam().line)), std::string::npos)
        << what;
  }
}

INSTANTIATE_TEST_SUITE_P(All, DictErrors,
                         ::testing::Values(BadDict{"a a\nb 1.5 b\n", "Probability malformed 1.5", 2},
                                           BadDict{"a 0 a\n", "Probability malformed 0", 1},
                                           BadDict{"a 0.5x a\n", "Probability malformed", 1},
                                           BadDict{"a [A] [B] a\n", "Only single outsym", 1},
                                           BadDict{"a a [A]\n", "Only single outsym", 1},
                                           BadDict{"x y\n\"a b\n", "bad quoting", 2}));

TEST(Dict, MissingFile) {
  try {
    Dictionary::load("/nonexistent/dict");
    FAIL();
  } catch (const HtkError& e) {
    EXPECT_EQ(e.code(), 8010);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dict"), std::string::npos);
  }
}

}  // namespace
