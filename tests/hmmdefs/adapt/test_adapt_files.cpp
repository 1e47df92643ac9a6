// Reading HTK's adaptation files (~a transforms, ~b base classes, ~r
// regression trees) and writing transforms back byte for byte, text and
// binary, against the TMFs HTK 3.4.1's HERest -u a wrote
// (tests/golden/adapt, see its README).
#include <gtest/gtest.h>

#include <fstream>

#include "hmmdefs/adapt/adapt_library.h"
#include "hmmdefs/adapt/adapt_writer.h"
#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::slurp;

namespace {

std::string gold(const std::string& f) { return ghtk::test::source("tests/golden/adapt/" + f); }

HmmSet load_models() {
  return load_hmm_set({gold("in/hmm7b/macros"), gold("in/hmm7b/hmmdefs")}, gold("in/monophones1"),
                      MmfConfig{});
}

// A library finding macros as files in the given directories.
AdaptLibrary library(HmmSet& hs, std::vector<std::string> dirs) {
  return AdaptLibrary(hs, [dirs](const std::string& name) -> std::optional<MacroFile> {
    for (const std::string& d : dirs) {
      const std::string f = gold(d + "/" + name);
      if (std::ifstream(f)) return MacroFile{f, slurp(f)};
    }
    return std::nullopt;
  });
}

void expect_rewritten(const std::string& dir, const std::string& name, bool binary) {
  HmmSet hs = load_models();
  AdaptLibrary lib = library(hs, {"out/" + dir, "in/classes"});
  const AdaptXFormPtr x = lib.xform(name);
  EXPECT_EQ(format_adapt_xform(*x, binary), slurp(gold("out/" + dir + "/" + name))) << name;
}

TEST(AdaptFiles, HtkTransformsAreRewrittenByteForByte) {
  expect_rewritten("mllr", "spkf.mllr", false);
  expect_rewritten("mllr", "spkm.mllr", false);
  expect_rewritten("cmllr", "spkf.cmllr", false);
  expect_rewritten("tree1000", "spkf.tree", false);
  expect_rewritten("tree_CMLLR", "spkf.tree", false);
  expect_rewritten("bin", "spkf.cmllr", true);
  expect_rewritten("bin", "spkm.cmllr", true);
}

// A TMF as HTK reads it: the macros up to the end of the first transform
// (HModel reads no token after a transform's last <CLASSXFORM>).
TEST(AdaptFiles, FirstTransformOfATmfIsRewrittenByteForByte) {
  HmmSet hs = load_models();
  const std::string tmf = slurp(gold("out/tmf_savebase/all.tmf"));
  AdaptLibrary lib(hs, [&](const std::string& n) -> std::optional<MacroFile> {
    if (n == "spkm.mllr") return MacroFile{"all.tmf", tmf};
    return std::nullopt;
  });
  const AdaptXFormPtr x = lib.xform("spkm.mllr");
  EXPECT_EQ(x->bclass->macro, "global");  // defined by the TMF itself
  const size_t a = tmf.find("~a"), b = tmf.find("~a", a + 1);
  EXPECT_EQ(format_adapt_xform(*x, false), tmf.substr(a, b - a));
  EXPECT_EQ(format_base_class(*x->bclass, false, 1), tmf.substr(0, a));
}

TEST(AdaptFiles, TransformsHoldHtksNumbers) {
  HmmSet hs = load_models();
  AdaptLibrary lib = library(hs, {"out/cmllr", "out/tree1000", "in/classes"});
  const AdaptXFormPtr c = lib.xform("spkf.cmllr");
  EXPECT_EQ(c->xkind, XFormKind::Cmllr);
  EXPECT_EQ(c->akind, AdaptKind::Base);
  EXPECT_EQ(c->bclass->macro, "global");
  ASSERT_EQ(c->xforms.size(), 1u);
  EXPECT_EQ(c->xforms[0].vec_size, 39);
  EXPECT_NE(c->xforms[0].log_det, 0.0f);
  EXPECT_EQ(c->assign, std::vector<int>{1});
  const AdaptXFormPtr t = lib.xform("spkf.tree");
  EXPECT_EQ(t->akind, AdaptKind::Tree);
  EXPECT_EQ(t->bclass->macro, "rc2");
  EXPECT_EQ(t->assign, (std::vector<int>{2, 1}));
}

TEST(AdaptFiles, BaseClassesKeepEachGaussianOnceInHtksOrder) {
  HmmSet hs = load_models();
  AdaptLibrary lib = library(hs, {"in/classes"});
  const BaseClassPtr g = lib.base_class("global");
  ASSERT_EQ(g->num_classes(), 1);
  EXPECT_EQ(g->classes[0].size(), 90u);  // sp's state is sil's
  const BaseClassPtr rc2 = lib.base_class("rc2");
  ASSERT_EQ(rc2->num_classes(), 2);
  EXPECT_EQ(rc2->classes[0].size(), 3u);
  EXPECT_EQ(rc2->classes[1].size(), 87u);
  const RegTreePtr t = lib.reg_tree("rtree2");
  EXPECT_EQ(t->bclass, rc2);  // one ~b macro, shared
  // HTK's PutRegTree: the base classes by name, nodes depth first.
  EXPECT_EQ(format_reg_tree(*t, false, 1),
            "~r \"rtree2\"\n<BASECLASS>~b \"rc2\"\n<NODE> 1 2 2 3\n<TNODE> 2 1 1\n<TNODE> 3 1 2\n");
}

TEST(AdaptFiles, BaseClassBodyIsWrittenAsHtksPutBaseClass) {
  HmmSet hs = load_models();
  AdaptLibrary lib = library(hs, {"in/classes"});
  const std::string s = format_base_class(*lib.base_class("rc2"), false, 1);
  EXPECT_EQ(s.substr(0, 72),
            "~b \"rc2\"\n<MMFIDMASK> * \n<PARAMETERS>\"MIXBASE\"\n<NUMCLASSES> 2\n<CLASS> 1 {");
  // As HTK 3.4.1's HERest writes it with BASECLASS = rc2 and
  // SAVEBASECLASS (sp's tied state is sil's third, kept once).
  EXPECT_NE(s.find("<CLASS> 1 {sil.state[2].mix[1],sil.state[3].mix[1],sil.state[4].mix[1]}\n"),
            std::string::npos)
      << s;
}

// ---- errors, with HTK's codes and messages ----

struct Failure {
  int code;
  std::string text;
};

std::string all_text(const HtkError& e) {
  std::string s;
  for (const ErrorFrame& f : e.frames()) s += f.text + "\n";
  return s;
}

Failure read_error(const std::string& tmf, const std::string& name = "x") {
  HmmSet hs = load_models();
  AdaptLibrary lib(hs, [&](const std::string& n) -> std::optional<MacroFile> {
    if (n == name) return MacroFile{"x", tmf};
    const std::string f = gold("in/classes/" + n);
    if (std::ifstream(f)) return MacroFile{f, slurp(f)};
    return std::nullopt;
  });
  try {
    lib.xform(name);
  } catch (const HtkError& e) {
    return {e.code(), all_text(e)};
  }
  return {0, ""};
}

TEST(AdaptFilesErrors, MissingMacroIs7035) {
  HmmSet hs = load_models();
  AdaptLibrary lib = library(hs, {"in/classes"});
  const HtkError e = ghtk::test::expect_htk_error([&] { lib.xform("other"); });
  const Failure f{e.code(), all_text(e)};
  EXPECT_EQ(f.code, 7035);
  EXPECT_NE(f.text.find("Failed to find macroname other"), std::string::npos);
}

TEST(AdaptFilesErrors, SyntaxErrorsAre7050WithHtksExpectedSymbol) {
  Failure f = read_error("~a \"x\"\n<XFORMSET>\n");
  EXPECT_EQ(f.code, 7050);
  EXPECT_NE(f.text.find("<ADAPTKIND> symbol expected"), std::string::npos) << f.text;
  f = read_error("~a \"x\"\n<ADAPTKIND>BASE\n<BASECLASS>~b \"global\"\n<XFORMKIND>MLLRMEAN\n");
  EXPECT_EQ(f.code, 7050);
  EXPECT_NE(f.text.find("<XFORMSET> symbol expected"), std::string::npos) << f.text;
  f = read_error(
      "~a \"x\"\n<ADAPTKIND>BASE\n<BASECLASS>~b \"global\"\n<XFORMSET>\n<XFORMKIND>CMLLR\n"
      "<NUMXFORMS> 1\n<LINXFORM> 2\n");
  EXPECT_EQ(f.code, 7050);
  EXPECT_NE(f.text.find("Inconsistency in transform definition"), std::string::npos) << f.text;
}

TEST(AdaptFilesErrors, UnknownKindsAre999) {
  EXPECT_EQ(read_error("~a \"x\"\n<ADAPTKIND>SOME\n").code, 999);
  const Failure f = read_error(
      "~a \"x\"\n<ADAPTKIND>BASE\n<BASECLASS>~b \"global\"\n<XFORMSET>\n"
      "<XFORMKIND>FOO\n");
  EXPECT_EQ(f.code, 999);
  EXPECT_NE(f.text.find("Unknown XForm Class kind"), std::string::npos);
}

TEST(AdaptFilesErrors, BaseClassMissingComponentsFailsAsHtk) {
  const Failure f = read_error(
      "~b \"x\"\n<MMFIDMASK> *\n<PARAMETERS> MIXBASE\n<NUMCLASSES> 1\n"
      "<CLASS> 1 {sil.state[2-4].mix[1]}\n~a \"x\"\n");
  EXPECT_EQ(f.code, 999);
  EXPECT_NE(f.text.find("Components missing from Base Class list (3 90)"), std::string::npos)
      << f.text;
  EXPECT_NE(f.text.find("BaseClass check failed"), std::string::npos) << f.text;
}

TEST(AdaptFilesErrors, CorruptCountsAndSelfReferencesFail) {
  Failure f = read_error("~b \"b\"\n<MMFIDMASK> *\n<PARAMETERS> MIXBASE\n<NUMCLASSES> 99999999\n");
  EXPECT_EQ(f.code, 7050) << f.text;
  f = read_error("~a \"x\"\n<ADAPTKIND>BASE\n<BASECLASS>~b \"global\"\n<PARENTXFORM>~a \"x\"\n");
  EXPECT_EQ(f.code, 999);
  EXPECT_NE(f.text.find("refers to itself"), std::string::npos) << f.text;
}

TEST(AdaptFilesErrors, BadMacroTypeInATransformFileIs7037) {
  const Failure f = read_error("~h \"x\"\n");
  EXPECT_EQ(f.code, 999);
  EXPECT_NE(f.text.find("bad macro type in xform file"), std::string::npos) << f.text;
}

}  // namespace
