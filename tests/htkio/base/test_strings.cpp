#include <gtest/gtest.h>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

using namespace ghtk;

TEST(Strings, ParseQuotedAndEscaped) {
  std::string t = "  plain \"two words\" 'it\\'s' a\\040b \\\"q";
  size_t p = 0;
  bool q = false;
  EXPECT_EQ(parse_string(t, p, &q).value(), "plain");
  EXPECT_FALSE(q);
  EXPECT_EQ(parse_string(t, p, &q).value(), "two words");
  EXPECT_TRUE(q);
  EXPECT_EQ(parse_string(t, p).value(), "it's");
  EXPECT_EQ(parse_string(t, p).value(), "a b");
  EXPECT_EQ(parse_string(t, p).value(), "\"q");
  EXPECT_FALSE(parse_string(t, p).has_value());
}

TEST(Strings, UnterminatedQuoteIs5013) {
  std::string t = "\"abc";
  size_t p = 0;
  try {
    parse_string(t, p);
    FAIL();
  } catch (const HtkError& e) {
    EXPECT_EQ(e.code(), 5013);
  }
}

TEST(Strings, RewriteFollowsHtkRule) {
  EXPECT_EQ(rewrite_string("PoS"), "PoS");
  EXPECT_EQ(rewrite_string("a\\b"), "a\\\\b");
  EXPECT_EQ(rewrite_string("\"x"), "'\"x'");
  EXPECT_EQ(rewrite_string("'x"), "\"'x\"");
  EXPECT_EQ(rewrite_string("a\nb"), "a\\012b");
  EXPECT_EQ(rewrite_string("x", '"'), "\"x\"");
}

TEST(Strings, RoundTrip) {
  for (std::string s : {"a b", "\"quoted\"", "back\\slash", "tab\there", "'s"}) {
    std::string w = rewrite_string(s, '"');
    size_t p = 0;
    EXPECT_EQ(parse_string(w, p).value(), s) << w;
  }
}

TEST(Strings, PathHelpers) {
  EXPECT_EQ(base_name("corpus/data/u1.usr"), "u1.usr");
  EXPECT_EQ(strip_extension("corpus/data/u1.usr"), "corpus/data/u1");
  EXPECT_EQ(strip_extension("a.b/c"), "a.b/c");
  EXPECT_EQ(extension_of("x/u1.usr"), "usr");
  EXPECT_EQ(dir_of("x/y/u1.usr"), "x/y/");
  EXPECT_EQ(join_path("d", "f"), "d/f");
  EXPECT_EQ(join_path("", "f"), "f");
}

TEST(Strings, StrictNumbers) {
  EXPECT_EQ(parse_long(" 42 ").value(), 42);
  EXPECT_FALSE(parse_long("4x").has_value());
  EXPECT_DOUBLE_EQ(parse_double("-1.5e3").value(), -1500.0);
  EXPECT_FALSE(parse_double("").has_value());
}
