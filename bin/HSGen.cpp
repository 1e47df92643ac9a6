// HSGen: generate random sentences from a word network.
#include <ctime>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tools/hsgen.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{"HSGen",
                "HSGen [options] latticeFile dictFile",
                {{'l', "", "", "Include line numbers", "off"},
                 {'n', "i", "N", "Number of sentences to generate", "100"},
                 {'q', "", "", "Suppress sentence output", "off"},
                 {'r', "i", "N", "Random seed (HTK: clock % 257)", "clock"},
                 {'s', "", "", "Compute grammar stats", "off"},
                 standard_option('T')},
                3419, ""};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    HSGenJob job;
    SentenceGenOptions& opt = job.gen;
    opt.line_numbers = a.has('l');
    opt.quiet = a.has('q');
    opt.stats = a.has('s');
    if (a.has('n')) opt.count = static_cast<int>(a.checked_int('n', 1, 1000000));
    opt.trace = a.has('T') ? static_cast<int>(a.checked_int('T', 0, 7)) : 0;
    opt.seed = a.has('r') ? a.integer('r') : static_cast<long>(std::time(nullptr) % 257);
    if (a.positional().size() < 1) raise(3419, "HSGen: lattice file name expected");
    if (a.positional().size() < 2) raise(3419, "HSGen: dictionary file name expected");
    job.lattice_file = a.positional()[0];
    job.dict_file = a.positional()[1];
    run_hsgen(job, r);
    return 0;
  });
}
