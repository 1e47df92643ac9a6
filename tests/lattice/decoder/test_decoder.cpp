// The decoder as a library: the grasp network's shape as HTK builds it,
// results identical to HTK's rec.mlf, streaming finality (traceback
// convergence) and record garbage collection that changes nothing, for
// one token per state and for N-best token sets.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/config.h"
#include "htkio/labels/label.h"
#include "htkio/parm/parm.h"
#include "htkio/slf/slf.h"
#include "lattice/decoder/decode_labels.h"
#include "lattice/decoder/decoder.h"
#include "lattice/decoder/lattice_file.h"
#include "lattice/network/network.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;
using ghtk::test::slurp;

namespace {

struct Grasp {
  HmmSet hs;
  std::unique_ptr<DecoderModels> models;
  Dictionary dict;
  Network net;
  Config cfg;
  Grasp() {
    add_mmf(hs, golden("htk/hmm10/hmmdefs"));
    make_hmm_set(hs, golden("htk/models.lst"));
    load_hmm_set(hs, "", "", MmfConfig{});
    models = std::make_unique<DecoderModels>(hs);
    dict = Dictionary::load(golden("htk/dict"));
    net = expand_network(read_slf(golden("htk/grasp.slf")), dict, lookup());
    cfg.set("", "TARGETKIND", "USER");
  }
  ModelLookup lookup() const {
    const DecoderModels* m = models.get();
    return [m](const std::string& u, int* h, bool* tee) {
      *h = m->find(u);
      if (*h < 0) return false;
      *tee = m->hmm(*h).tee;
      return true;
    };
  }
  Observations data(const std::string& name) const {
    return read_observations(golden("corpus/data/" + name + ".usr"), cfg);
  }
};

std::vector<std::string> words_of(const DecodeResult& r) {
  std::vector<std::string> w;
  for (const auto& a : r.arcs)
    if (!a.is_final && a.pron) w.push_back(a.pron->word);
  return w;
}

}  // namespace

TEST(Network, GraspNetworkHasHtksShape) {
  Grasp g;
  // HTK 3.4.1: "Created network with 45 nodes / 88 links".
  EXPECT_EQ(g.net.num_nodes(), 45);
  EXPECT_EQ(g.net.num_links(), 88);
  // Links a token crosses within a frame (word ends) come first.
  for (const NetNode& n : g.net.nodes) {
    bool seen_other = false;
    for (int i = 0; i < n.num_links; ++i) {
      bool tr0 = g.net.nodes[g.net.links_of(n)[i].node].tr0;
      EXPECT_FALSE(tr0 && seen_other);
      seen_other = seen_other || !tr0;
    }
    if (n.kind == NetNode::Hmm) {
      EXPECT_TRUE(n.wd0);
    }
  }
}

TEST(Network, PronunciationsAndNullWords) {
  Grasp g;
  Dictionary d = Dictionary::parse("A SIL\nA GARB REL\nA SIL\nB []\n", "test dict");
  Lattice lat = parse_slf("VERSION=1.0\nN=3 L=2\nI=0 W=!NULL\nI=1 W=A\nI=2 W=B\nJ=0 S=0 E=1\nJ=1 S=1 E=2\n",
                          "test slf");
  Network net = expand_network(lat, d, g.lookup());
  // !NULL: 1 word node; A: two distinct pronunciations (the repeated one is
  // dropped) = 3 HMMs + 2 word ends; B without units: 1 word end; plus the
  // initial and final nodes.
  EXPECT_EQ(net.num_nodes(), 1 + 5 + 1 + 2);
  int word_ends = 0;
  for (const NetNode& n : net.nodes) word_ends += n.kind == NetNode::Word && n.pron;
  EXPECT_EQ(word_ends, 3);
}

TEST(Network, MissingWordAndUnitAreHtkErrors) {
  Grasp g;
  Dictionary d = Dictionary::parse("A XYZ\n", "test dict");
  Lattice lat = parse_slf("VERSION=1.0\nN=2 L=1\nI=0 W=A\nI=1 W=Q\nJ=0 S=0 E=1\n", "test slf");
  HtkError e = test::expect_htk_error([&] { expand_network(lat, d, g.lookup()); });
  EXPECT_EQ(e.code(), 8251);
  EXPECT_STREQ(e.what(), "ReadLattice: Word Q not in dict");
  lat.nodes[1].word = "A";
  e = test::expect_htk_error([&] { expand_network(lat, d, g.lookup()); });
  EXPECT_EQ(e.code(), 8231);
  e = test::expect_htk_error([&] { lattice_from_words({"A", "Z"}, "", d); });
  EXPECT_EQ(e.code(), 8220);
}

TEST(Decoder, LabelsAsHtkRecMlf) {
  Grasp g;
  Decoder dec(g.net, *g.models, DecoderOptions{});
  Observations o = g.data("u2_test_002");
  dec.start();
  for (int t = 0; t < o.frames(); ++t) dec.process(o.data.row(t).data());
  DecodeResult r = dec.finish();
  ASSERT_TRUE(r.survived);
  std::string text = format_label_text(transcription_from_result(r, *g.models, LabelScoring{}));
  std::string rec = slurp(golden("htk/rec.mlf"));
  std::string entry = "\"corpus/data/u2_test_002.rec\"\n";
  size_t at = rec.find(entry);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(text, rec.substr(at + entry.size(), text.size()));
  EXPECT_EQ(rec.substr(at + entry.size() + text.size(), 2), ".\n");
}

TEST(Decoder, WordsBecomeFinalBeforeTheEndAndMatchTheBatchResult) {
  Grasp g;
  Observations o = g.data("u1_test_002");
  // Without a beam a token may stay in the first SIL for ever, so nothing
  // is final before the end; -t 3000 keeps the labels of rec.mlf.
  DecoderOptions opt;
  opt.gen_beam = 3000;
  Decoder dec(g.net, *g.models, opt);
  dec.start();
  std::vector<std::string> streamed;
  int first_final_frame = -1;
  for (int t = 0; t < o.frames(); ++t) {
    dec.process(o.data.row(t).data());
    for (const FinalWord& w : dec.take_final_words()) {
      if (first_final_frame < 0) first_final_frame = t + 1;
      EXPECT_LE(w.end_frame, t + 1);
      streamed.push_back(w.pron->word);
    }
  }
  DecodeResult r = dec.finish();
  std::vector<std::string> all = words_of(r);
  ASSERT_LE(streamed.size(), all.size());
  EXPECT_GT(streamed.size(), all.size() / 2);  // most words are out before the end
  EXPECT_GT(first_final_frame, 0);
  EXPECT_LT(first_final_frame, o.frames() / 2);
  EXPECT_EQ(streamed, std::vector<std::string>(all.begin(), all.begin() + streamed.size()));
}

TEST(Decoder, GarbageCollectionChangesNothing) {
  Grasp g;
  Observations o = g.data("u1_test_001");
  auto decode = [&](size_t gc, bool states) {
    DecoderOptions opt;
    opt.gc_records = gc;
    opt.states = states;
    opt.gen_beam = 3000;
    Decoder dec(g.net, *g.models, opt);
    dec.start();
    std::vector<std::string> streamed;
    for (int rep = 0; rep < 3; ++rep)  // a long stream: the file three times
      for (int t = 0; t < o.frames(); ++t) {
        dec.process(o.data.row(t).data());
        for (const FinalWord& w : dec.take_final_words()) streamed.push_back(w.pron->word);
      }
    DecodeResult r = dec.finish();
    LabelScoring sc;
    sc.states = states;
    EXPECT_GT(streamed.size(), 10u);
    return format_label_text(transcription_from_result(r, *g.models, sc)) + "|" +
           std::to_string(streamed.size());
  };
  EXPECT_EQ(decode(16, true), decode(size_t(1) << 40, true));
  EXPECT_EQ(decode(16, false), decode(size_t(1) << 40, false));
}

TEST(Decoder, GarbageCollectionKeepsNBestLatticesIntact) {
  Grasp g;
  Observations o = g.data("u2_test_002");
  auto decode = [&](size_t gc, bool states) {
    DecoderOptions opt;
    opt.gc_records = gc;
    opt.states = states;
    opt.n_toks = 4;
    opt.gen_beam = opt.n_beam = 300;
    Decoder dec(g.net, *g.models, opt);
    dec.start();
    for (int rep = 0; rep < 2; ++rep)
      for (int t = 0; t < o.frames(); ++t) dec.process(o.data.row(t).data());
    DecodeResult r = dec.finish();
    EXPECT_TRUE(r.survived);
    EXPECT_GT(r.lattice.arcs.size(), 2 * r.arcs.size());  // alternatives were kept
    std::string text = format_hvite_lattice(r.lattice, *g.models, LatticeFields(), LatticeHeader());
    LabelScoring sc;
    sc.states = states;
    for (const auto& path : best_paths(r.lattice, 3)) {
      DecodeResult one;
      one.arcs = path_arcs(r.lattice, path);
      text += format_label_text(transcription_from_result(one, *g.models, sc));
    }
    return text;
  };
  EXPECT_EQ(decode(16, true), decode(size_t(1) << 40, true));
  EXPECT_EQ(decode(16, false), decode(size_t(1) << 40, false));
}
