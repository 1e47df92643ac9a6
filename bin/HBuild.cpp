// HBuild: build a word network from a word list (word loop), a back-off
// bigram (-n), a matrix bigram (-m) or a word-pair grammar (-w), or flatten
// a multi-level lattice (-x).
#include <utility>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tools/hbuild.h"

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
    HBuildJob job;
    job.word_list = a.positional()[0];
    job.lattice_file = a.positional()[1];
    for (auto [letter, source] : {std::pair{'x', HBuildJob::Source::Lattice},
                                  std::pair{'m', HBuildJob::Source::MatrixBigram},
                                  std::pair{'n', HBuildJob::Source::BackoffBigram},
                                  std::pair{'w', HBuildJob::Source::WordPair}})
      if (a.has(letter)) {
        job.source = source;
        job.source_file = a.str(letter);
      }
    if (a.has('s')) job.start_end = std::make_pair(a.str('s', 0), a.str('s', 1));
    if (a.has('t')) job.bracket = std::make_pair(a.str('t', 0), a.str('t', 1));
    if (a.has('z')) job.zap_unknown = a.has('u') ? a.str('u') : std::string("!NULL");
    job.binary = a.has('b');
    run_hbuild(job, r);
    return 0;
  });
}
