// The contexts of an HMM list (HTK's DefineContexts) and the model chosen
// for a phone in context (FindModel), on hand-made lists.
#include <gtest/gtest.h>

#include <map>

#include "lattice/network/model_contexts.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;

namespace {

// Logical names, each its own physical model except where mapped.
struct List {
  std::vector<std::string> names;
  std::map<std::string, int> hmm;
  explicit List(std::vector<std::string> n) : names(std::move(n)) {
    for (size_t i = 0; i < names.size(); ++i) hmm[names[i]] = static_cast<int>(i);
  }
  ModelLookup lookup() const {
    return [this](const std::string& u, int* h, bool* tee) {
      auto it = hmm.find(u);
      if (it == hmm.end()) return false;
      *h = it->second;
      *tee = u == "sp";
      return true;
    };
  }
};

const List kTri({"sil", "sp", "a-b+c", "b+c", "a-b", "b", "b-c+a", "a"});

}  // namespace

TEST(ModelContexts, ContextsComeFromTheNamesInFirstSeenOrder) {
  // Order of first sight: c before a, b not seen (as HTK numbers its labels).
  ModelContexts cx(kTri.lookup(), {}, kTri.names, {"c", "a"});
  ASSERT_EQ(cx.num_contexts(), 3);
  EXPECT_EQ(cx.name(1), "c");
  EXPECT_EQ(cx.name(2), "a");
  EXPECT_EQ(cx.name(3), "b");
  EXPECT_TRUE(cx.has_left());
  EXPECT_TRUE(cx.has_right());
  // b and c have context variants; a and sil do not.
  EXPECT_FALSE(cx.independent("b"));
  EXPECT_FALSE(cx.independent("c"));
  EXPECT_TRUE(cx.independent("a"));
  EXPECT_TRUE(cx.independent("sil"));
  // sil and sp are context free: word boundaries, or skipped across words.
  EXPECT_EQ(cx.context("sil"), 0);
  cx.set_cross(4);
  EXPECT_EQ(cx.context("sil"), -1);
  EXPECT_EQ(cx.context("a-b+c"), 3);
  EXPECT_EQ(cx.context("b-c+a"), 1);
  EXPECT_EQ(cx.name(0), "<undef>");
  HtkError e = expect_htk_error([&] { cx.name(4); });
  EXPECT_EQ(e.code(), 8290);
}

TEST(ModelContexts, FindModelTriesTheContextNameThenThePhone) {
  ModelContexts cx(kTri.lookup(), {}, kTri.names, {"c", "a"});
  const int a = 2, c = 1;
  EXPECT_EQ(cx.find(a, "b", c).hmm, 2);  // a-b+c
  EXPECT_EQ(cx.find(0, "b", c).hmm, 3);  // b+c
  EXPECT_EQ(cx.find(a, "b", 0).hmm, 4);  // a-b
  EXPECT_EQ(cx.find(0, "b", 0).hmm, 5);  // b
  EXPECT_EQ(cx.find(c, "b", c).hmm, 5);  // c-b+c missing: b
  EXPECT_EQ(cx.find(a, "a", c).hmm, 7);  // a is context independent
  EXPECT_EQ(cx.find(0, "q", 0).hmm, -1);
  HtkError e = expect_htk_error([&] { cx.get(a, "q", 0); });
  EXPECT_EQ(e.code(), 8231);
  EXPECT_EQ(e.frames().back().text, "GetHCIModel: Cannot find hmm [a-]q[+???]");
}

TEST(ModelContexts, BiphoneSettingsChooseTheName) {
  NetworkOptions right;
  right.force_right_bi = true;
  ModelContexts r(kTri.lookup(), right, kTri.names, {});
  const int a = r.left_of({"a", "b"}, 1, 0), c = r.right_of({"b", "c"}, 0, 0);
  EXPECT_EQ(r.find(a, "b", c).hmm, 3);  // b+c
  NetworkOptions left;
  left.force_left_bi = true;
  ModelContexts l(kTri.lookup(), left, kTri.names, {});
  EXPECT_EQ(l.find(a, "b", c).hmm, 4);  // a-b
  NetworkOptions none;
  none.allow_cxt_exp = false;
  ModelContexts n(kTri.lookup(), none, kTri.names, {});
  EXPECT_EQ(n.find(a, "b", c).hmm, 5);  // b
}

TEST(ModelContexts, AContextFreeModelWithVariantsIsHtkError8230) {
  const List bad({"c-a+c", "sp", "a-sp+c"});
  HtkError e = expect_htk_error([&] { ModelContexts(bad.lookup(), {}, bad.names, {}); });
  EXPECT_EQ(e.code(), 8230);
  EXPECT_EQ(e.frames().back().text, "DefineContexts: Context free models must be context independent (sp)");
}

TEST(ModelContexts, BasePhoneStripsBothContexts) {
  EXPECT_EQ(base_phone("a-b+c"), "b");
  EXPECT_EQ(base_phone("b+c"), "b");
  EXPECT_EQ(base_phone("a-b"), "b");
  EXPECT_EQ(base_phone("sil"), "sil");
}
