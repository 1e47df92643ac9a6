// HParse: compile an HTK grammar into an SLF word network.
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tools/hparse.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{"HParse",
                "HParse [options] netFile latFile",
                {{'b', "", "", "output lattice in binary", "ascii"},
                 {'c', "", "", "set V1.x compatability mode", "off"},
                 {'d', "s", "s", "output dictionary to file s", "none"},
                 {'l', "", "", "include LM log probs in lattice", "off"},
                 standard_option('T')},
                3119, ""};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    HParseJob job;
    job.grammar.compat = a.has('c') || a.config().bool_or("HPARSE", "V1COMPAT", false);
    if (a.positional().size() < 1) raise(3119, "HParse: network file name expected");
    if (a.positional().size() < 2) raise(3119, "HParse: output lattice file name expected");
    if (a.has('d') && !job.grammar.compat)
      raise(3119, "HParse: Dictionary only valid in compatability mode");
    job.grammar_file = a.positional()[0];
    job.lattice_file = a.positional()[1];
    job.dict_file = a.str_or('d', "");
    job.lm = a.has('l');
    job.binary = a.has('b');
    run_hparse(job, r);
    return 0;
  });
}
