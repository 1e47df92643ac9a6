// HBuild -w (word-pair grammar -> word network) against HTK 3.4.1: the
// expected networks below are HTK 3.4.1 HBuild's output for the same input.
#include <gtest/gtest.h>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "lattice/wordnet/word_pair_grammar.h"
#include "tests/lattice/wordnet/word_pair_fixture.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

TEST(HBuildWordPair, NetworkAsHTK) {
  SlfWriteOptions w;
  w.lm = true;
  Dictionary wl = Dictionary::parse(t::kWpWords, "wl");
  EXPECT_EQ(format_slf(build_word_pair(parse_word_pair(t::kWpGrammar, "wp", wl)), w), t::kWpHtkNet);
}

TEST(HBuildWordPair, GrammarsHTKCannotBuildAreRefused) {
  Dictionary wl = Dictionary::parse(t::kWpWords, "wl");
  // No sentence starts.
  EXPECT_THROW(build_word_pair(parse_word_pair("/**/\n>PoS\n SENTENCE-END\n", "wp", wl)), HtkError);
  // A follower without an entry of its own.
  EXPECT_THROW(build_word_pair(parse_word_pair("/**/\n>SENTENCE-END\n PoS\n>PoS\n REL\n", "wp", wl)), HtkError);
  EXPECT_THROW(parse_word_pair("  \n", "wp", wl), HtkError);
}

}  // namespace
