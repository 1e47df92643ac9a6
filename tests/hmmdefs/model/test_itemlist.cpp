// HHEd item lists on the golden models: types, members and HTK's order
// (lists are built by prepending, so the last match comes first).
#include <gtest/gtest.h>

#include "hmmdefs/model/itemlist.h"
#include "htkio/base/error.h"
#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

HmmSet& golden_set() {
  static HmmSet hs = load_mmf(golden("htk/hmm10/hmmdefs"), golden("htk/models.lst"));
  return hs;
}

ItemList parse(const std::string& text, char type = ' ') {
  size_t pos = 0;
  ItemList l = parse_item_list(text, pos, golden_set(), type);
  EXPECT_EQ(pos, text.size());
  return l;
}

}  // namespace

TEST(ItemList, StreamsOfAllModels) {
  ItemList l = parse("{*.state[2-4].mix}", 'p');
  EXPECT_EQ(l.type, 'p');
  ASSERT_EQ(l.items.size(), 51u);  // 17 models x states 2-4
  // HTK prepends twice: the matched models (table order PE ... GARB) form
  // the list GARB ... PE, whose states are then prepended one by one, so
  // the list runs PE state 4 first to GARB state 2 last.
  EXPECT_EQ(l.items.front().hmm->name, "PE");
  EXPECT_EQ(l.items.front().state, 4);
  EXPECT_EQ(l.items.front().stream, 1);
  EXPECT_EQ(l.items.back().hmm->name, "GARB");
  EXPECT_EQ(l.items.back().state, 2);
}

TEST(ItemList, KindsOfItems) {
  ItemList t = parse("{(PoS,PoH).transP}");
  EXPECT_EQ(t.type, 't');
  ASSERT_EQ(t.items.size(), 2u);
  EXPECT_EQ(t.items[0].hmm->name, "PoS");
  EXPECT_EQ(t.items[1].hmm->name, "PoH");
  EXPECT_EQ(parse("{SIL,GARB}").type, 'h');
  EXPECT_EQ(parse("{SIL.state[3]}").type, 's');
  ItemList u = parse("{SIL.state[2].mix[1].mean}");
  EXPECT_EQ(u.type, 'u');
  ASSERT_EQ(u.items.size(), 1u);
  EXPECT_EQ(u.items[0].mix, 1);
  EXPECT_EQ(parse("{ \"SIL\" . state [2,4] . stream[1].mix[1] . cov }").type, 'v');
  EXPECT_EQ(parse("{SIL.state[2,4]}").items.size(), 2u);
  EXPECT_EQ(parse("{T?I*.state[2]}").items.size(), 2u);  // TVI, TVII
  EXPECT_TRUE(parse("{NOSUCH.transP}").empty());
}

TEST(ItemList, Errors) {
  size_t pos = 0;
  HtkError e = expect_htk_error([&] { parse_item_list("{SIL.foo}", pos, golden_set()); });
  EXPECT_EQ(e.code(), 7230);
  EXPECT_NE(std::string(e.what()).find("Unknown Keyword"), std::string::npos) << e.what();
  pos = 0;
  e = expect_htk_error([&] { parse_item_list("{SIL.transP,PoS.state[2]}", pos, golden_set()); });
  EXPECT_EQ(e.code(), 7231);
  pos = 0;
  e = expect_htk_error([&] { parse_item_list("SIL.transP}", pos, golden_set()); });
  EXPECT_EQ(e.code(), 7230);
  pos = 0;
  e = expect_htk_error([&] { parse_item_list("{SIL.state[2-3]", pos, golden_set()); });
  EXPECT_NE(std::string(e.what()).find("} expected"), std::string::npos) << e.what();
}

// A 19-digit index is clamped like any index out of range (it used to
// overflow a long); 20 digits are HTK's "Integer too long!".
TEST(ItemList, HugeIndicesAreClamped) {
  const ItemList huge = parse("{SIL.state[9999999999999999999].mix}", 'p');
  const ItemList beyond = parse("{SIL.state[1000].mix}", 'p');
  EXPECT_EQ(huge.items.size(), beyond.items.size());
  EXPECT_EQ(huge.type, beyond.type);
  size_t pos = 0;
  HtkError e =
      expect_htk_error([&] { parse_item_list("{SIL.state[99999999999999999999]}", pos, golden_set()); });
  EXPECT_NE(std::string(e.what()).find("Integer too long!"), std::string::npos) << e.what();
}
