// Reading and writing input transforms (~j, <INPUTXFORM>) in process:
// HTK's use counts decide macro or inline, text and binary agree, and the
// parser's errors name HTK's expected symbol.
#include <gtest/gtest.h>

#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/mmf/mmf_lexer.h"
#include "hmmdefs/mmf/mmf_parser.h"
#include "hmmdefs/model/likelihood.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::slurp;

namespace {

std::string input(const std::string& f) { return ghtk::test::source("tests/golden/inxform/in/" + f); }
std::string htk(const std::string& f) { return ghtk::test::source("tests/golden/inxform/htk/" + f); }

HmmSet load(const std::string& mmf) { return load_hmm_set({input(mmf)}, input("list"), MmfConfig{}); }

TEST(MmfInputXForm, MacroReferencedFromTheOptionsIsReadAsHtk) {
  HmmSet hs = load("xfset.mmf");
  ASSERT_TRUE(hs.input_xform);
  const InputXForm& x = *hs.input_xform;
  EXPECT_EQ(x.macro, "xf2");
  EXPECT_EQ(x.nuse, 0);  // HTK's LoadInputXForm does not count this use
  EXPECT_EQ(x.mmf_id_mask, "*");
  EXPECT_EQ(x.xform.vec_size, 4);
  ASSERT_EQ(x.xform.bias.size(), 4u);
  EXPECT_EQ(x.xform.bias[1], -0.5f);
  ASSERT_EQ(x.xform.blocks.size(), 1u);
  EXPECT_EQ(x.xform.blocks[0].rows, 4);
  EXPECT_EQ(x.xform.blocks[0].m[4 * 3], 0.3f);  // row 4, column 1
}

TEST(MmfInputXForm, TextAndBinaryFilesHoldTheSameTransform) {
  HmmSet t = load("xfset.mmf"), b = load("xfsetb.mmf");
  fix_all_gconsts(t);  // as HHEd does before saving
  EXPECT_EQ(format_mmf(t, 1, false, MmfConfig{}), format_mmf(b, 1, false, MmfConfig{}));
  EXPECT_EQ(format_mmf(t, 1, false, MmfConfig{}), slurp(htk("reload_text/out.mmf")));
  EXPECT_EQ(format_mmf(t, 1, true, MmfConfig{}), slurp(htk("reload_to_binary/out.mmf")));
}

TEST(MmfInputXForm, SaveInputXFormOffLeavesItOut) {
  HmmSet hs = load("xfset.mmf");
  MmfConfig cfg;
  cfg.save_input_xform = false;
  EXPECT_EQ(format_mmf(hs, 1, false, cfg), slurp(htk("no_save_xform/out.mmf")));
}

TEST(MmfInputXForm, UndefinedMacroIsHtksFatalError) {
  std::string mmf = slurp(input("xfset.mmf"));
  mmf.replace(mmf.find("~j \"xf2\""), 8, "~j \"zz\"");
  HmmSet hs;
  MmfSource src("bad.mmf", mmf, false);
  const HtkError e = ghtk::test::expect_htk_error([&] { MmfParser(hs, src, nullptr).load_all_macros(1, true, true); });
  EXPECT_EQ(e.code(), 7035);
  EXPECT_EQ(e.frames().back().text, "Failed to find macroname xf2");
}

// Each damaged transform stops at HTK's HMError text.
TEST(MmfInputXForm, SyntaxErrorsNameTheExpectedSymbol) {
  const std::string head = "<MMFIDMASK> * <USER>\n<LINXFORM><VECSIZE> 2\n";
  const std::pair<std::string, std::string> cases[] = {
      {"<MMFIDMASK> * <VECSIZE> 2", "parameter kind symbol expected"},
      {"<USER>", "<MMFIDMASK> symbol expected in GetInputXForm"},
      {head + "<BLOCK> 1", "<BLOCKINFO> symbol expected"},
      {head + "<BLOCKINFO> 1 2\n<BLOCK> 2", "Inconsistency in transform definition"},
      {head + "<BLOCKINFO> 1 2\n<BLOCK> 1\n<XFORM> 2 2\n1 0 0", "Transform Matrix expected"},
      {head + "<BLOCKINFO> 1 2\n<BLOCK> 1\n<XFORM> 2 2\n1 0 0 1 <OFFSET>", ""},
      {head + "<OFFSET>\n<MEAN> 2 1 1", "<BIAS> symbol expected in GetBias"},
      {head + "<BLOCKINFO> 0", "Number of transform blocks expected"},
  };
  for (const auto& [text, message] : cases) {
    HmmSet hs;
    MmfSource src("t.xf", text, false);
    if (message.empty()) {  // a complete transform, then a stray keyword: left for the caller
      EXPECT_TRUE(MmfParser(hs, src, nullptr).load_xform_file("t.xf")) << text;
      continue;
    }
    const HtkError e = ghtk::test::expect_htk_error([&] { MmfParser(hs, src, nullptr).load_xform_file("t.xf"); });
    EXPECT_EQ(e.code(), 7050) << text;
    EXPECT_EQ(e.frames().back().text.rfind("HMError: " + message + " at ", 0), 0u) << e.frames().back().text;
  }
}

// MATTRANFN's file (LoadInputXForm with no model set): the transform with
// or without its ~j header, named after the file; a bad header is HTK's
// pair of 999 errors, fatal.
TEST(MmfInputXForm, StandaloneTransformFiles) {
  const std::string body =
      "<MMFIDMASK> * <USER> <PREQUAL>\n<LINXFORM><VECSIZE> 1\n<BLOCKINFO> 1 1\n<BLOCK> 1\n"
      "<XFORM> 1 2\n0.5 2\n";
  for (const std::string& text : {body, "~j \"t.xf\"\n" + body}) {
    HmmSet hs;
    MmfSource src("d/t.xf", text, false);
    const InputXFormPtr x = MmfParser(hs, src, nullptr).load_standalone_xform("t.xf");
    ASSERT_TRUE(x);
    EXPECT_EQ(x->macro, "t.xf");
    EXPECT_TRUE(x->pre_qual);
    EXPECT_EQ(x->xform.blocks.at(0).m, (std::vector<float>{0.5f, 2.0f}));
  }
  const std::pair<std::string, std::string> bad[] = {
      {"~b \"t.xf\"\n" + body, "Only Input Transform can be specified with no model set d/t.xf"},
      {"~j \"u\"\n" + body, "Inconsistent macro names  t.xf and u in file d/t.xf"},
      {"~j ", "Input XForm macro name expected in macro file d/t.xf"},
  };
  for (const auto& [text, message] : bad) {
    auto load = [&] {
      HmmSet hs;
      MmfSource src("d/t.xf", text, false);
      MmfParser(hs, src, nullptr).load_standalone_xform("t.xf");
    };
    EXPECT_THROW(load(), HtkFatalError) << text;
    const HtkError e = ghtk::test::expect_htk_error(load);
    ASSERT_EQ(e.frames().size(), 2u) << text;
    EXPECT_EQ(e.frames()[0].code, 999);
    EXPECT_EQ(e.frames()[0].text, "LoadInputXForm: " + message);
    EXPECT_EQ(e.frames()[1].text, "Cannot correctly load input transform from file d/t.xf");
  }
}

}  // namespace
