#include "tools/hbuild.h"

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/dict/dict.h"
#include "htkio/dict/lattice_words.h"
#include "htkio/slf/slf.h"
#include "lattice/wordnet/bigram_net.h"
#include "lattice/wordnet/matrix_bigram.h"
#include "lattice/wordnet/net_queries.h"
#include "lattice/wordnet/word_loop.h"
#include "lattice/wordnet/word_pair_grammar.h"

namespace ghtk {
namespace {

Lattice flattened_lattice(const std::string& path, const Dictionary& words,
                          const std::string& word_list) {
  Lattice in;
  const std::string text = read_file(path, 3010, "LoadLattice ", "Cannot open lattice file");
  try {
    in = parse_slf(text, path);
    require_words_in_dict(in, words, path, word_list);
  } catch (HtkError& e) {
    e.wrap(3010, "LoadLattice : ReadLattice failed");
    throw;
  }
  return expand_sublattices(in);
}

Lattice build(const HBuildJob& job, const Dictionary& words, Reporter& r) {
  const bool trace = r.tracing(1);
  const std::string& f = job.source_file;
  switch (job.source) {
    case HBuildJob::Source::Lattice:
      return flattened_lattice(f, words, job.word_list);
    case HBuildJob::Source::MatrixBigram: {
      if (trace) r.printf("Reading bigram from file %s\n", f.c_str());
      MatrixBigram bg = parse_matrix_bigram(read_source_file(f, 8110, "ReadLModel: Can't open file"), f, r);
      if (trace) r.printf("Converting matrix bigram -> lattice\n");
      return build_matrix_bigram(bg, words, job.start_end ? job.start_end->first : "!ENTER",
                                 job.start_end ? job.start_end->second : "!EXIT",
                                 job.zap_unknown);
    }
    case HBuildJob::Source::BackoffBigram: {
      if (trace) r.printf("Reading bigram from file %s\n", f.c_str());
      BigramNetOptions o;
      if (job.start_end) {
        o.enter = job.start_end->first;
        o.exit = job.start_end->second;
      }
      o.zap_unknown = job.zap_unknown;
      BackoffBigram lm = parse_arpa_bigram(read_source_file(f, 8110, "ReadLModel: Can't open file"), f);
      if (trace) r.printf("Converting back-off bigram -> lattice\n");
      return build_backoff_bigram(lm, words, o);
    }
    case HBuildJob::Source::WordPair: {
      if (r.trace()) r.printf("Loading word-pair grammar %s\n", f.c_str());
      WordPairGrammar g = parse_word_pair(read_file(f, 3010, "ReadWPGrammar", "Cannot open word-pair grammar file"), f, words);
      if (trace) r.printf("Word-pair grammar %s loaded\n", f.c_str());
      return build_word_pair(g, job.bracket);
    }
    case HBuildJob::Source::WordLoop:
      break;
  }
  return build_word_loop(words, job.bracket);
}

}  // namespace

void run_hbuild(const HBuildJob& job, Reporter& r) {
  const Dictionary words =
      with_frame(3013, "HBuild: ReadDict failed", [&] { return Dictionary::load(job.word_list); });
  const Lattice lat = build(job, words, r);
  SlfWriteOptions w;
  w.lm = true;
  w.binary = job.binary;
  if (r.tracing(1)) r.printf("Saving lattice to file %s\n", job.lattice_file.c_str());
  write_slf(job.lattice_file, lat, w, 3011);
}

}  // namespace ghtk
