// HSGen against HTK 3.4.1: the same sentences and statistics for the same
// seed (HTK seeds with the clock modulo 257; the outputs below are HTK's
// for seeds 83 and 94), and every sentence accepted by its network.
#include <gtest/gtest.h>

#include <cstdlib>

#include "htkio/base/files.h"
#include "lattice/wordnet/grammar.h"
#include "lattice/wordnet/net_queries.h"
#include "lattice/wordnet/sentence_gen.h"
#include "tests/lattice/wordnet/sentence_gen_fixture.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;

namespace {

TEST(Rand48, MatchesPosixDrand48) {
  Rand48 r(83);
  srand48(83);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(r.next(), drand48());
}

TEST(HSGen, UniformChoicesAsHTK) {
  SentenceGenOptions o;
  o.count = 4;
  o.stats = true;
  o.line_numbers = true;
  o.seed = 83;
  auto res = generate_sentences(read_slf(golden("htk/grasp.slf")), Dictionary::load(golden("htk/dict")), o);
  EXPECT_EQ(res.output, ghtk::test::kHtkSentencesSeed83);
}

TEST(HSGen, LmWeightedChoicesAndOutSymsAsHTK) {
  SlfWriteOptions w;
  w.lm = true;
  Lattice lat = parse_slf(
      format_slf(compile_grammar(test::slurp(golden("formats/hparse/repeat.gram")), golden("formats/hparse/repeat.gram")).lattice, w), "rl.slf");
  Dictionary d = Dictionary::parse("GARB GARB\nREL REL\nSIL SIL\nTip\nTpd [T]\n", "r.dict");
  SentenceGenOptions o;
  o.count = 6;
  o.stats = true;
  o.seed = 94;
  EXPECT_EQ(generate_sentences(lat, d, o).output, R"TXT(SIL T REL GARB SIL 
Tip REL Tip REL T REL SIL 
SIL SIL Tip REL SIL 
Tip REL SIL 
T REL Tip REL T REL SIL 
SIL Tip REL Tip REL GARB SIL 
Number of Nodes = 10 [4 null], Vocab Size = 5
Entropy = 1.174099,  Perplexity = 2.256519
6 Sentences: average len = 5.7, min=3, max=7
)TXT");
}

TEST(HSGen, SentencesAreAcceptedByTheNetwork) {
  for (const char* g : {"htk/grasp", "formats/hparse/nested", "formats/hparse/repeat",
                        "formats/hparse/alt_opt"}) {
    Lattice lat = read_slf(golden(std::string(g) + ".slf"));
    Dictionary d;
    for (const auto& w : network_words(lat)) d.add(Pronunciation{w, "", false, 1.0, {w}});
    SentenceGenOptions o;
    o.count = 200;
    o.quiet = true;
    o.keep_sentences = true;
    o.seed = 7;
    auto res = generate_sentences(lat, d, o);
    ASSERT_EQ(res.sentences.size(), 200u);
    EXPECT_TRUE(res.output.empty());
    for (const auto& s : res.sentences) ASSERT_TRUE(accepts(lat, s)) << g;
  }
}

TEST(HSGen, WordMissingFromDictionaryPrintedAsItIs) {
  Dictionary d = Dictionary::parse("SIL SIL\n", "d");
  Lattice lat = read_slf(golden("htk/grasp.slf"));
  SentenceGenOptions o;
  o.count = 1;
  EXPECT_FALSE(generate_sentences(lat, d, o).output.empty());
}

}  // namespace
