// HParse against HTK 3.4.1: byte-identical SLF for the golden grammars and
// for grammars run through HTK's HParse when these tests were written
// (their outputs are inlined below), same language, and every error path.
#include <gtest/gtest.h>

#include <ostream>

#include "htkio/base/files.h"
#include "htkio/slf/slf.h"
#include "lattice/wordnet/grammar.h"
#include "lattice/wordnet/net_queries.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;
using ghtk::test::golden;

namespace {

std::string compile(const std::string& text, SlfWriteOptions w = {}, GrammarOptions o = {}) {
  return format_slf(compile_grammar(text, "test.gram", o).lattice, w);
}

class GoldenGrammar : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenGrammar, ByteIdenticalToHTK) {
  std::string stem = golden(GetParam());
  CompiledGrammar out = compile_grammar(test::slurp(stem + ".gram"), stem + ".gram");
  EXPECT_EQ(format_slf(out.lattice), ghtk::test::slurp(stem + ".slf"));
}

TEST_P(GoldenGrammar, SameLanguageAsHTK) {
  std::string stem = golden(GetParam());
  Lattice ours = compile_grammar(test::slurp(stem + ".gram"), stem + ".gram").lattice;
  Lattice htk = read_slf(stem + ".slf");
  auto a = word_sequences(ours, 8), b = word_sequences(htk, 8);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

INSTANTIATE_TEST_SUITE_P(All, GoldenGrammar,
                         ::testing::Values("formats/hparse/alt_opt", "formats/hparse/repeat",
                                           "formats/hparse/nested", "htk/grasp"));

TEST(HParse, GraspLanguage) {
  Lattice lat = read_slf(golden("htk/grasp.slf"));
  EXPECT_TRUE(accepts(lat, {"SIL", "PoS", "REL", "SIL"}));
  EXPECT_TRUE(accepts(lat, {"SIL", "GARB", "Tip", "GARB", "REL", "GARB", "SIL", "Add", "REL", "SIL"}));
  EXPECT_FALSE(accepts(lat, {"SIL", "PoS", "SIL"}));
  EXPECT_FALSE(accepts(lat, {"SIL", "PoS", "REL"}));
  EXPECT_FALSE(accepts(lat, {"SIL", "GARB", "GARB", "PoS", "REL", "SIL"}));
}

// Context-dependent loop with a variable context and explicit loop ends.
const char* kTriGram = "$ctx = a | b;\n( sil << a-b+a | b-a+b | ctx-c+ctx | TLOOP_BEGIN+a | TLOOP_END >> sil )\n";
const char* kTriSlf = R"SLF(VERSION=1.0
N=6    L=7    
I=0    W=sil                 
I=1    W=a-b+a               
I=2    W=b-a+b               
I=3    W=sil                 
I=4    W=!NULL               
I=5    W=!NULL               
J=0     S=1    E=0    
J=1     S=2    E=0    
J=2     S=2    E=1    
J=3     S=1    E=2    
J=4     S=3    E=2    
J=5     S=5    E=3    
J=6     S=0    E=4    
)SLF";
const char* kTriLmSlf = R"SLF(VERSION=1.0
N=6    L=7    
I=0    W=sil                 
I=1    W=a-b+a               
I=2    W=b-a+b               
I=3    W=sil                 
I=4    W=!NULL               
I=5    W=!NULL               
J=0     S=1    E=0    l=-0.69    
J=1     S=2    E=0    l=-0.69    
J=2     S=2    E=1    l=-0.69    
J=3     S=1    E=2    l=-0.69    
J=4     S=3    E=2    l=0.00     
J=5     S=5    E=3    l=0.00     
J=6     S=0    E=4    l=0.00     
)SLF";

TEST(HParse, TriLoopAsHTK) {
  EXPECT_EQ(compile(kTriGram), kTriSlf);
  SlfWriteOptions w;
  w.lm = true;
  EXPECT_EQ(compile(kTriGram, w), kTriLmSlf);
}

TEST(HParse, TriLoopWithVariableElementAsHTK) {
  // "a" names a variable, so the element a+b is replaced by p | q.
  EXPECT_EQ(compile("$ctx = a | b;\n$a = p | q;\n( << a+b | b-a | ctx-c+ctx >> )\n"), R"SLF(VERSION=1.0
N=9    L=17   
I=0    W=!NULL               
I=1    W=!NULL               
I=2    W=ctx-c+ctx           
I=3    W=p                   
I=4    W=!NULL               
I=5    W=q                   
I=6    W=p                   
I=7    W=!NULL               
I=8    W=q                   
J=0     S=2    E=1    
J=1     S=4    E=1    
J=2     S=7    E=1    
J=3     S=0    E=2    
J=4     S=7    E=2    
J=5     S=0    E=3    
J=6     S=2    E=3    
J=7     S=7    E=3    
J=8     S=3    E=4    
J=9     S=5    E=4    
J=10    S=0    E=5    
J=11    S=2    E=5    
J=12    S=7    E=5    
J=13    S=0    E=6    
J=14    S=6    E=7    
J=15    S=8    E=7    
J=16    S=0    E=8    
)SLF");
}

TEST(HParse, EscapesCommentsExternalNamesAsHTK) {
  EXPECT_EQ(compile(R"SLF(/* escapes and external names */
$a = x\|y | "q" | z%ext;  /* a comment
   spanning lines */
( { $a } \(p\) [ m%% ] )
)SLF"), R"SLF(VERSION=1.0
N=8    L=11   
I=0    W=m                   
I=1    W=(p)                 
I=2    W=z                   
I=3    W=!NULL               
I=4    W=\"q"                
I=5    W=x|y                 
I=6    W=!NULL               
I=7    W=!NULL               
J=0     S=1    E=0    
J=1     S=3    E=1    
J=2     S=3    E=2    
J=3     S=2    E=3    
J=4     S=4    E=3    
J=5     S=5    E=3    
J=6     S=7    E=3    
J=7     S=3    E=4    
J=8     S=3    E=5    
J=9     S=0    E=6    
J=10    S=1    E=6    
)SLF");
}

TEST(HParse, CompatModeLatticeAndDictionaryAsHTK) {
  GrammarOptions o;
  o.compat = true;
  CompiledGrammar out = compile_grammar(R"SLF($w1 = WD_BEGIN%one w ah n WD_END%one;
$w2 = WD_BEGIN%two t uw WD_END%two | WD_BEGIN%two t u WD_END%two;
( sil < $w1 | $w2 | sp%% > sil%SIL )
)SLF", "compat.gram", o);
  EXPECT_EQ(out.num_word_begin, 3);
  EXPECT_EQ(format_slf(out.lattice), R"SLF(VERSION=1.0
N=9    L=15   
I=0    W=sil                 
I=1    W=sp                  
I=2    W=!NULL               
I=3    W=two                 
I=4    W=two                 
I=5    W=one                 
I=6    W=sil                 
I=7    W=!NULL               
I=8    W=!NULL               
J=0     S=2    E=0    
J=1     S=2    E=1    
J=2     S=6    E=1    
J=3     S=1    E=2    
J=4     S=3    E=2    
J=5     S=4    E=2    
J=6     S=5    E=2    
J=7     S=2    E=3    
J=8     S=6    E=3    
J=9     S=2    E=4    
J=10    S=6    E=4    
J=11    S=2    E=5    
J=12    S=6    E=5    
J=13    S=8    E=6    
J=14    S=0    E=7    
)SLF");
  EXPECT_EQ(out.dict.format(), R"SLF(one                              w ah n
sil             [SIL]            sil
sp              []               sp
two                              t u
)SLF");
}

TEST(HParse, BinaryRoundTrip) {
  SlfWriteOptions w;
  w.binary = true;
  w.lm = true;
  std::string bin = compile(kTriGram, w);
  EXPECT_NE(bin.find("I~"), std::string::npos);
  Lattice back = parse_slf(bin, "bin");
  SlfWriteOptions t;
  t.lm = true;
  EXPECT_EQ(format_slf(back, t), kTriLmSlf);
}

struct BadGrammar {
  const char* text;
  int code;
  const char* message;
  int line, column;
};

// Test names show the expected message, not the struct's bytes.
void PrintTo(const BadGrammar& b, std::ostream* os) { *os << b.message; }

class HParseErrors : public ::testing::TestWithParam<BadGrammar> {};

TEST_P(HParseErrors, ReportsPosition) {
  const BadGrammar& b = GetParam();
  try {
    compile_grammar(b.text, "bad.gram");
    FAIL() << "no error for " << b.text;
  } catch (const GrammarError& e) {
    EXPECT_EQ(e.code(), b.code);
    EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.gram"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), b.line) << b.text;
    EXPECT_EQ(e.column(), b.column) << b.text;
  } catch (const HtkError& e) {
    EXPECT_EQ(e.code(), b.code) << e.what();
    EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
    EXPECT_EQ(b.line, 0) << "expected a GrammarError for " << b.text;
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, HParseErrors,
    ::testing::Values(BadGrammar{"( a", 3150, ") expected", 1, 4},
                      BadGrammar{"a )", 3150, "variable expected", 1, 1},
                      BadGrammar{"( a ] )", 3150, ") expected", 1, 5},
                      BadGrammar{"$x ( a )", 3150, "= expected", 1, 4},
                      BadGrammar{"$x = a\n ( a )", 3150, "; expected", 2, 7},
                      BadGrammar{"( a ) b", 3150, "Garbage at end of file", 1, 7},
                      BadGrammar{"( a % )", 3150, "External name expected", 1, 7},
                      BadGrammar{"( [ a )", 3150, "] expected", 1, 7},
                      BadGrammar{"( { a )", 3150, "} expected", 1, 7},
                      BadGrammar{"( < a )", 3150, "> expected", 1, 7},
                      BadGrammar{"( << a )", 3150, ">> expected", 1, 8},
                      BadGrammar{"( )", 3150, "Factor expected", 1, 3},
                      BadGrammar{"( a | )", 3150, "Factor expected", 1, 7},
                      BadGrammar{"", 3150, "( expected", 1, 1},
                      BadGrammar{"( a /* open", 3150, "Unterminated comment", 1, 5},
                      BadGrammar{"( $undef )", 3130, "Variable undef is undefined", 0, 0}));

TEST(HParse, CaretPointsAtColumn) {
  try {
    compile_grammar("( a ] )\n", "bad.gram");
    FAIL();
  } catch (const GrammarError& e) {
    EXPECT_EQ(e.caret(), "( a ] )\n    ^");
  }
}

TEST(HParse, LastDefinitionOfAVariableWins) {
  // HTK expands variables once the whole file is read.
  Lattice lat = compile_grammar("$v = a;\n$w = $v;\n$v = b;\n( $w )\n", "t").lattice;
  EXPECT_EQ(word_sequences(lat, 3), (std::set<WordSeq>{{"b"}}));
}

}  // namespace

// Grammars HTK 3.4.1 crashes on: an optional or looped body in a tri-loop
// (HTK follows a null pointer), and nesting deeper than its stack allows.
TEST(HParse, MalformedTriLoopsAndDeepNestingAreErrors) {
  for (const char* g : {"( << [a] >> )", "( << {a} >> )", "( << [a|b] >> )"}) {
    HtkError e = expect_htk_error([&] { compile_grammar(g, "t.gram"); });
    EXPECT_EQ(e.code(), 3131) << g;
    EXPECT_NE(std::string(e.what()).find("MakeTriLoop: Incorrectly formed tri-loop detected"),
              std::string::npos)
        << g;
  }
  const int n = 5001;
  std::string deep = "(" + std::string(n, '[') + "a" + std::string(n, ']') + ")";
  HtkError e = expect_htk_error([&] { compile_grammar(deep, "d.gram"); });
  EXPECT_EQ(e.code(), 3150);
  EXPECT_NE(std::string(e.what()).find("Grammar nested more than 5000 deep"), std::string::npos);
  const int ok = 4999;
  EXPECT_NO_THROW(compile_grammar("(" + std::string(ok, '(') + "a" + std::string(ok, ')') + ")", "ok.gram"));
}
