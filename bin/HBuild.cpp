// HBuild: build a word network from a word list (word loop), a back-off
// bigram (-n), a matrix bigram (-m) or a word-pair grammar (-w), or flatten
// a multi-level lattice (-x).
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "lattice/wordnet/word_loop.h"
#include "lattice/wordnet/bigram_net.h"
#include "lattice/wordnet/matrix_bigram.h"
#include "lattice/wordnet/word_pair_grammar.h"
#include "lattice/wordnet/net_queries.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{"HBuild",
                "HBuild [options] wordList latFile",
                {{'b', "", "", "binary lattice output", "ASCII"},
                 {'m', "s", "s", "load matrix bigram from s", "off"},
                 {'n', "s", "s", "load back-off bigram from s", "off"},
                 {'s', "ss", "s1 s2", "s1/s2 are bigram start/end labels", "!ENTER !EXIT"},
                 {'t', "ss", "s1 s2", "bracket word-loop/pair with s1 s2", "off"},
                 {'u', "s", "s", "set unknown symbol to s", "!NULL"},
                 {'w', "s", "s", "load word-pair grammar from s", "off"},
                 {'x', "s", "s", "load multi-level lattice from s", "off"},
                 {'z', "", "", "ignore ngrams with unknown symbol", "off"},
                 standard_option('T')},
                3019, ""};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    int kinds = a.has('m') + a.has('n') + a.has('w') + a.has('x');
    if (kinds > 1) raise(3019, "HBuild: Can only specifiy one of -m, -n, -w, -x");
    if (a.positional().size() < 1) raise(3019, "HBuild: Word List file name expected");
    if (a.positional().size() < 2) raise(3019, "HBuild: output lattice file name expected");
    Dictionary words;
    try {
      words = Dictionary::load(a.positional()[0]);
    } catch (HtkError& e) {
      e.wrap(3013, "HBuild: ReadDict failed");
      throw;
    }
    Lattice lat;
    if (a.has('x')) {
      Lattice in;
      try {
        in = read_slf(a.str('x'));
      } catch (HtkError& e) {
        e.wrap(3010, "LoadLattice : ReadLattice failed");
        throw;
      }
      for (const auto& w : network_words(in))
        if (!words.find(w)) raise(8251, "ReadLattice: Word " + w + " not in dict");
      lat = expand_sublattices(in);
    } else if (a.has('m')) {
      if (a.trace() & 1) r.printf("Reading bigram from file %s\n", a.str('m').c_str());
      MatrixBigram bg = read_matrix_bigram(a.str('m'), r);
      if (a.trace() & 1) r.printf("Converting matrix bigram -> lattice\n");
      std::optional<std::string> zap;
      if (a.has('z')) zap = a.has('u') ? a.str('u') : std::string("!NULL");
      lat = build_matrix_bigram(bg, words, a.has('s') ? a.str('s', 0) : "!ENTER",
                                a.has('s') ? a.str('s', 1) : "!EXIT", zap);
    } else if (a.has('n')) {
      if (a.trace() & 1) r.printf("Reading bigram from file %s\n", a.str('n').c_str());
      BigramNetOptions o;
      if (a.has('s')) {
        o.enter = a.str('s', 0);
        o.exit = a.str('s', 1);
      }
      if (a.has('z')) o.zap_unknown = a.has('u') ? a.str('u') : std::string("!NULL");
      BackoffBigram lm = read_arpa_bigram(a.str('n'));
      if (a.trace() & 1) r.printf("Converting back-off bigram -> lattice\n");
      lat = build_backoff_bigram(lm, words, o);
    } else {
      std::optional<std::pair<std::string, std::string>> bracket;
      if (a.has('t')) bracket = std::make_pair(a.str('t', 0), a.str('t', 1));
      if (a.has('w')) {
        if (a.trace()) r.printf("Loading word-pair grammar %s\n", a.str('w').c_str());
        WordPairGrammar g = read_word_pair(a.str('w'), words);
        if (a.trace() & 1) r.printf("Word-pair grammar %s loaded\n", a.str('w').c_str());
        lat = build_word_pair(g, bracket);
      } else {
        lat = build_word_loop(words, bracket);
      }
    }
    SlfWriteOptions w;
    w.lm = true;
    w.binary = a.has('b');
    if (a.trace() & 1) r.printf("Saving lattice to file %s\n", a.positional()[1].c_str());
    write_slf(a.positional()[1], lat, w);
    return 0;
  });
}
