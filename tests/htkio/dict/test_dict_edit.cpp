// HDMan's edit commands on one word buffer, against results worked out by
// hand from HTK 3.4.1's HDMan (its quirks included), and its script and
// source readers.
#include <gtest/gtest.h>

#include "htkio/dict/dict_script.h"
#include "htkio/dict/dict_source.h"
#include "htkio/dict/dict_word_edit.h"
#include "tests/support/testing.h"

using namespace ghtk;

namespace {

DictPron pron(std::vector<std::string> phones, const std::string& source = "src") {
  phones.insert(phones.begin(), "#");
  phones.push_back("#");
  return {phones, 1.0f, source};
}

std::vector<std::string> inner(const DictPron& p) { return {p.phones.begin() + 1, p.phones.end() - 1}; }

DictWord edited(DictWord w, const std::string& script, bool is_input = false) {
  Reporter rep("HDMan", static_cast<std::FILE*>(nullptr));
  DictEditEnv env;
  env.is_input = is_input;
  edit_dict_word(w, parse_dict_script(script, "s.ded", is_input), env, rep);
  return w;
}

using V = std::vector<std::string>;

TEST(DictEdit, TriphonesKeepTheBoundaryFree) {
  DictWord w{"AB", "AB", {pron({"a", "sp", "b"})}};
  w.prons[0].phones[2] = "#";  // a word boundary inside the word (-b)
  EXPECT_EQ(edited(w, "TC x\n").prons[0].phones, (V{"#", "x-a", "#", "b+x", "#"}));
  EXPECT_EQ(inner(edited({"A", "A", {pron({"a", "b", "c"})}}, "TC\n").prons[0]),
            (V{"a+b", "a-b+c", "b-c"}));
  EXPECT_EQ(inner(edited({"A", "A", {pron({"a", "b"})}}, "LC s\n").prons[0]), (V{"s-a", "a-b"}));
  EXPECT_EQ(inner(edited({"A", "A", {pron({"a", "b"})}}, "RC\n").prons[0]), (V{"a+b", "b"}));
}

TEST(DictEdit, AppendSilencesCopiesEachPronunciation) {
  DictWord w = edited({"A", "A", {pron({"a"}), pron({"b"})}}, "AS sp sil\n");
  ASSERT_EQ(w.prons.size(), 4u);
  EXPECT_EQ(inner(w.prons[0]), (V{"a", "sp"}));
  EXPECT_EQ(inner(w.prons[1]), (V{"b", "sp"}));
  EXPECT_EQ(inner(w.prons[2]), (V{"b", "sil"}));  // the last pronunciation's copy first
  EXPECT_EQ(inner(w.prons[3]), (V{"a", "sil"}));
}

TEST(DictEdit, DeleteSourceSkipsTheNextPronunciation) {
  DictWord w{"A", "A", {pron({"a"}, "x"), pron({"b"}, "x"), pron({"c"}, "y")}};
  w = edited(w, "DS x\n");
  ASSERT_EQ(w.prons.size(), 2u);
  EXPECT_EQ(inner(w.prons[0]), V{"b"});
}

TEST(DictEdit, MergeSplitReplaceDeleteStress) {
  EXPECT_EQ(inner(edited({"A", "A", {pron({"sil", "sp", "a"})}}, "MP sil sil sp\n").prons[0]),
            (V{"sil", "a"}));
  EXPECT_EQ(inner(edited({"A", "A", {pron({"aw", "t"})}}, "SP aw a w\n").prons[0]), (V{"a", "w", "t"}));
  EXPECT_EQ(inner(edited({"A", "A", {pron({"ah0", "ey12"})}}, "RS cmu\n").prons[0]), (V{"ah", "ey1"}));
  EXPECT_EQ(inner(edited({"A", "A", {pron({"a", "d", "b"})}}, "DP d\nRP x a b\n").prons[0]), (V{"x", "x"}));
  EXPECT_EQ(edited({"the", "the", {pron({"a"})}}, "FW the\nUW\n").prons[0].phones[1], "the.a");
  EXPECT_EQ(edited({"the", "the", {pron({"a"})}}, "UW\n", true).word, "the");  // done on reading
}

TEST(DictEdit, ContextReplaceWithSets) {
  const std::string s = "DC V a e\nCR X V t *\nCR Y # s V\n";
  EXPECT_EQ(inner(edited({"A", "A", {pron({"a", "t", "s", "e"})}}, s).prons[0]), (V{"a", "X", "s", "e"}));
  EXPECT_EQ(inner(edited({"A", "A", {pron({"s", "a"})}}, s).prons[0]), (V{"Y", "a"}));
}

TEST(DictEdit, DeleteDefinitionByPrefix) {
  DictWord w = edited({"A", "A", {pron({"a", "b"}), pron({"a", "c"})}}, "DD A a c\n");
  ASSERT_EQ(w.prons.size(), 1u);
  EXPECT_EQ(inner(w.prons[0]), (V{"a", "b"}));
  EXPECT_TRUE(edited({"A", "A", {pron({"a"})}}, "DW A\nRS bogus\n").prons.empty());  // stops once empty
}

TEST(DictEdit, ScriptErrors) {
  auto code = [](const std::string& s) {
    return test::expect_htk_error([&] { parse_dict_script(s, "s.ded", false); }).code();
  };
  EXPECT_EQ(code("XX\n"), 1450);
  EXPECT_EQ(code("CR a b c\n"), 1450);
  EXPECT_EQ(code("RS a b\n"), 1450);
  HtkError e = test::expect_htk_error([] { edited({"A", "A", {pron({"a"})}}, "RS bogus\n"); });
  EXPECT_EQ(std::string(e.frames()[0].text), "RemStress: Unknown stress marking bogus");
}

TEST(DictSource, GroupsWordsAndChecksTheOrder) {
  DictSourceOptions o;
  o.head_skip = 1;
  DictSource s("header\nA [X] 0.5 a\nA b\n# c\nB\n", "dir/lex", o);
  ASSERT_TRUE(s.scan_to("A"));
  EXPECT_EQ(s.word().outsym, "X");
  ASSERT_EQ(s.word().prons.size(), 2u);
  EXPECT_FLOAT_EQ(s.word().prons[0].prob, 0.5f);
  EXPECT_EQ(s.word().prons[1].source, "lex");
  EXPECT_FALSE(s.scan_to("AA"));
  EXPECT_EQ(*s.next_word(), "B");
  EXPECT_EQ(s.total_words(), 1);
  DictSource bad("B b\nA a\n", "bad", {});
  EXPECT_EQ(test::expect_htk_error([&] { bad.scan_to("C"); }).code(), 1452);
}

}  // namespace
