// Master label files: HTK's search rules (checked against HTK 3.4.1 HLEd
// runs on the same files), errors, and the golden MLFs read and rewritten
// byte for byte.
#include <gtest/gtest.h>

#include <filesystem>

#include "htkio/base/error.h"
#include "htkio/labels/label.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;
using ghtk::test::golden;
using ghtk::test::slurp;
using ghtk::test::spit;
using ghtk::test::TempDir;

namespace {

std::string first_name(const Transcription& t) { return t.first().labels.at(0).name; }

// Rewrites every entry of an MLF through LabelStore and MlfWriter.
std::string rewrite_mlf(const std::string& path, const std::string& out) {
  LabelStore store;
  store.add_mlf(path);
  MlfWriter w(out);
  for (const std::string& name : store.entry_names(0)) w.add(name, store.load(name));
  w.commit();
  return slurp(out);
}

}  // namespace

TEST(Mlf, GoldenReferenceFindsEntriesByBaseName) {
  LabelStore store;
  store.add_mlf(golden("corpus/ref.mlf"));
  Transcription t = store.load_for("corpus/data/u1_train_001.usr");
  const auto& l = t.first().labels;
  ASSERT_GE(l.size(), 3u);
  EXPECT_EQ(l[0].start, 0);
  EXPECT_EQ(l[0].end, 2600000);
  EXPECT_EQ(l[0].name, "SIL");
  EXPECT_EQ(l[2].name, "PoI");
  EXPECT_FALSE(l[0].score.has_value());
  EXPECT_TRUE(store.has("elsewhere/u2_test_003.usr"));
  EXPECT_FALSE(store.has("corpus/data/u3_test_001.usr"));
  EXPECT_EQ(store.entry_patterns(0).size(), 18u);
  EXPECT_EQ(store.entry_patterns(0)[0], "u1_train_001.lab");
  EXPECT_EQ(store.entry_names(0)[0], "*/u1_train_001.lab");
}

TEST(Mlf, GoldenMlfsRewriteByteForByte) {
  TempDir d;
  for (const char* f : {"corpus/ref.mlf", "htk/rec.mlf", "htk/align.mlf"})
    EXPECT_EQ(rewrite_mlf(golden(f), d / "out.mlf"), slurp(golden(f))) << f;
}

TEST(Mlf, AlignmentWordLevelIsAnAuxLabelOnFirstStates) {
  LabelStore store;
  store.add_mlf(golden("htk/align.mlf"));
  Transcription t = store.load("corpus/data/u1_test_001.rec");
  const auto& l = t.first().labels;
  EXPECT_EQ(l[0].name, "SIL[2]");
  EXPECT_EQ(l[0].aux_names, std::vector<std::string>{"SIL"});
  EXPECT_NEAR(*l[0].score, 4769.396484, 1e-3);
  EXPECT_TRUE(l[1].aux_names.empty());
}

TEST(Mlf, SubdirectorySearches) {
  TempDir d;
  std::filesystem::create_directories(d / "sub/y");
  std::filesystem::create_directories(d / "sub2");
  spit(d / "sub/a.lab", "0 1 simple\n");
  spit(d / "sub/y/b.lab", "0 1 full\n");
  spit(d / "sub2/c.lab", "0 1 c\n");
  spit(d / "dirs.mlf", "#!MLF!#\n\"*/a.lab\" -> \"" + d.path() + "/sub\"\n\"*/b.lab\" => \"" +
                           d.path() + "/sub\"\n\"x/y/c.lab\" -> \"" + d.path() + "/sub2\"\n");
  spit(d / "d2.mlf", "#!MLF!#\n\"*/b.lab\" -> \"" + d.path() + "/sub\"\n");
  LabelStore store;
  store.add_mlf(d / "dirs.mlf");
  EXPECT_EQ(first_name(store.load("x/y/a.lab")), "simple");
  EXPECT_EQ(first_name(store.load("x/y/b.lab")), "full");
  EXPECT_EQ(first_name(store.load("x/y/c.lab")), "c");
  LabelStore simple;
  simple.add_mlf(d / "d2.mlf");
  HtkError e = expect_htk_error([&] { simple.load("x/y/b.lab"); });
  EXPECT_EQ(e.code(), 6510);
  EXPECT_NE(std::string(e.what()).find("x/y/b.lab"), std::string::npos);
}

TEST(Mlf, EntryAfterLastHitIsTriedFirstAsHtkDoes) {
  TempDir d;
  spit(d / "dup.mlf",
       "#!MLF!#\n\"*/a.lab\"\nfirst\n.\n\"*/b.lab\"\nbee\n.\n\"*/a.lab\"\nsecond\n.\n");
  LabelStore store;
  store.add_mlf(d / "dup.mlf");
  EXPECT_EQ(first_name(store.load("x/b.lab")), "bee");
  EXPECT_EQ(first_name(store.load("x/a.lab")), "second");
  EXPECT_EQ(first_name(store.load("x/a.lab")), "first");
}

TEST(Mlf, FixedAndGeneralPatterns) {
  TempDir d;
  spit(d / "p.mlf",
       "#!MLF!#\n\"dir/one.lab\"\none\n.\n\n\"*/t?o.lab\"\ntwo\n.\n\"*/x/*.lab\"\nthree\n.\n"
       "\"*/last.lab\"\n0 1 last\n.");
  LabelStore store;
  store.add_mlf(d / "p.mlf");
  EXPECT_EQ(first_name(store.load("dir/one.lab")), "one");
  EXPECT_FALSE(store.has_label("other/one.lab"));
  EXPECT_EQ(first_name(store.load("a/b/two.lab")), "two");
  EXPECT_EQ(first_name(store.load("a/x/c.lab")), "three");
  EXPECT_EQ(first_name(store.load("last.lab")), "last");
}

// HTK reads a last entry without its "." as if the file ended it: a
// truncated MLF, which GraspHTK names instead.
TEST(Mlf, LastEntryWithoutDotIsAnError) {
  TempDir d;
  spit(d / "t.mlf", "#!MLF!#\n\"*/a.lab\"\n0 1 a\n.\n\"*/last.lab\"\n0 1 last\n");
  LabelStore store;
  HtkError e = expect_htk_error([&] { store.add_mlf(d / "t.mlf"); });
  EXPECT_EQ(e.code(), 6551);
  EXPECT_NE(std::string(e.what()).find("entry \"*/last.lab\" at line 5 of " + d / "t.mlf" +
                                       " has no terminating \".\""),
            std::string::npos)
      << e.what();
}

TEST(Mlf, LabelFilesBesideDataOrInLabelDir) {
  TempDir d;
  std::filesystem::create_directories(d / "labs");
  spit(d / "u1.lab", "0 10 beside\n");
  spit(d / "labs/u1.phn", "0 1600 h#\n");
  LabelStore store;
  EXPECT_EQ(store.label_name_for(d / "u1.usr"), d / "u1.lab");
  EXPECT_EQ(first_name(store.load_for(d / "u1.usr")), "beside");
  store.set_label_dir(d / "labs");
  store.set_label_ext("phn");
  store.set_format("TIMIT");
  Transcription t = store.load_for("elsewhere/u1.usr");
  EXPECT_EQ(t.first().labels[0].end, 1000000);
  EXPECT_EQ(expect_htk_error([&] { store.set_format("SCRIBE"); }).code(), 6572);
}

TEST(Mlf, ErrorsNameFileAndLine) {
  TempDir d;
  EXPECT_EQ(expect_htk_error([&] { LabelStore().add_mlf(d / "missing.mlf"); }).code(), 6510);
  spit(d / "empty.mlf", "");
  EXPECT_EQ(expect_htk_error([&] { LabelStore().add_mlf(d / "empty.mlf"); }).code(), 6513);
  spit(d / "nohead.mlf", "\"*/a.lab\"\na\n.\n");
  HtkError e = expect_htk_error([&] { LabelStore().add_mlf(d / "nohead.mlf"); });
  EXPECT_EQ(e.code(), 6551);
  EXPECT_NE(std::string(e.what()).find("header is missing"), std::string::npos);
  spit(d / "nosub.mlf", "#!MLF!#\n\"*/a.lab\" -> sub\n");
  e = expect_htk_error([&] { LabelStore().add_mlf(d / "nosub.mlf"); });
  EXPECT_EQ(e.code(), 6551);
  EXPECT_NE(std::string(e.what()).find("Missing subdir in MLF (line 2 of " + d.path()),
            std::string::npos)
      << e.what();
  spit(d / "junk.mlf", "#!MLF!#\n\"*/a.lab\"\na\n.\n0 1 b\n");
  e = expect_htk_error([&] { LabelStore().add_mlf(d / "junk.mlf"); });
  EXPECT_EQ(e.code(), 6551);
  EXPECT_NE(std::string(e.what()).find("line 5 of"), std::string::npos) << e.what();
  spit(d / "badlab.mlf", "#!MLF!#\n\"*/a.lab\"\n0 1 a\n.\n\"*/b.lab\"\n0 1 b\n5 6\n.\n");
  LabelStore store;
  store.add_mlf(d / "badlab.mlf");
  EXPECT_EQ(first_name(store.load("a.lab")), "a");
  e = expect_htk_error([&] { store.load("b.lab"); });
  EXPECT_EQ(e.code(), 6550);
  EXPECT_NE(std::string(e.what()).find("line 7 of " + d.path() + "/badlab.mlf"),
            std::string::npos)
      << e.what();
}

TEST(Mlf, EntriesAreReadFromTheFileWhenNeeded) {
  // As HTK, only the pattern table is kept: a label is read when loaded.
  TempDir d;
  spit(d / "a.mlf", "#!MLF!#\n\"*/a.lab\"\n0 1 a\n.\n\"*/b.lab\"\n0 1 b\n.\n");
  LabelStore store;
  store.add_mlf(d / "a.mlf");
  EXPECT_EQ(first_name(store.load("b.lab")), "b");
  spit(d / "a.mlf", "#!MLF!#\n");  // cut short after loading
  HtkError e = expect_htk_error([&] { store.load("b.lab"); });
  EXPECT_EQ(e.code(), 6510);
  EXPECT_NE(std::string(e.what()).find("entry \"*/b.lab\" of MLF " + d / "a.mlf"), std::string::npos) << e.what();
}

TEST(Mlf, FailedMlfLeavesTheStoreAsItWas) {
  TempDir d;
  spit(d / "good.mlf", "#!MLF!#\n\"*/a.lab\"\n0 1 a\n.\n");
  spit(d / "cut.mlf", "#!MLF!#\n\"*/b.lab\" -> sub\n\"*/a.lab\"\n0 1 x\n");
  LabelStore store;
  store.add_mlf(d / "good.mlf");
  EXPECT_EQ(expect_htk_error([&] { store.add_mlf(d / "cut.mlf"); }).code(), 6551);
  EXPECT_EQ(store.num_mlfs(), 1u);
  EXPECT_EQ(first_name(store.load("a.lab")), "a");
  EXPECT_FALSE(store.has_label("b.lab"));
}

TEST(Mlf, IsMlfFile) {
  TempDir d;
  spit(d / "a.mlf", "  #!MLF!#  \n");
  spit(d / "b.lab", "0 1 a\n");
  EXPECT_TRUE(is_mlf_file(d / "a.mlf"));
  EXPECT_FALSE(is_mlf_file(d / "b.lab"));
  EXPECT_FALSE(is_mlf_file(d / "none"));
}

TEST(Mlf, WriterOutputAppearsOnlyOnCommit) {
  TempDir d;
  MlfWriter w(d / "o.mlf");
  Transcription t = parse_label_text("0 100 a -1.5\n100 200 b -2\n", "x");
  w.add("corpus/data/u1_test_001.rec", t);
  EXPECT_FALSE(std::filesystem::exists(d / "o.mlf"));
  w.commit();
  EXPECT_EQ(slurp(d / "o.mlf"),
            "#!MLF!#\n\"corpus/data/u1_test_001.rec\"\n0 100 a -1.500000\n100 200 b -2.000000\n.\n");
  MlfWriter bad(d / "no/such/dir/o.mlf");
  bad.add("x.rec", t);  // the failure to create it is reported on commit
  EXPECT_EQ(expect_htk_error([&] { bad.commit(); }).code(), 6511);
  {
    MlfWriter dropped(d / "p.mlf");
    dropped.add("x.rec", t);
  }
  // Dropped without commit: neither the file nor its temporary is left.
  std::vector<std::string> left;
  for (const auto& f : std::filesystem::directory_iterator(d.path())) left.push_back(f.path().filename());
  EXPECT_EQ(left, std::vector<std::string>{"o.mlf"});
}

TEST(Mlf, LabelFileWriter) {
  TempDir d;
  write_label_file(d / "x.lab", parse_label_text("a\n///\nb\n", "x"));
  EXPECT_EQ(slurp(d / "x.lab"), "a\n///\nb\n");
}

TEST(Mlf, FinalDotWithoutLineEndIsALabelAsInHtk) {
  // HTK 3.4.1 (HLEd on this MLF) reads the last entry as "0 1 a" and ".".
  TempDir d;
  spit(d / "m.mlf", "#!MLF!#\n\"*/a.lab\"\n0 1 a\n.");
  LabelStore store;
  store.add_mlf(d / "m.mlf");
  EXPECT_EQ(format_label_text(store.load("a.lab")), "0 1 a\n.\n");
}
