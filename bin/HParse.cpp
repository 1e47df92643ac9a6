// HParse: compile an HTK grammar into an SLF word network.
#include <cstdio>

#include "htkio/base/cmdline.h"
#include "htkio/base/files.h"
#include "lattice/wordnet/grammar.h"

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
    HParseOptions opt;
    opt.compat = a.has('c') || a.config().bool_or("HPARSE", "V1COMPAT", false);
    if (a.positional().size() < 1) raise(3119, "HParse: network file name expected");
    if (a.positional().size() < 2) raise(3119, "HParse: output lattice file name expected");
    if (a.has('d') && !opt.compat)
      raise(3119, "HParse: Dictionary only valid in compatability mode");
    HParseOutput out;
    try {
      out = compile_grammar_file(a.positional()[0], opt, &r);
    } catch (const GrammarError& e) {
      std::fprintf(stderr, "%s\n", e.caret().c_str());
      throw;
    }
    if (a.has('d')) {
      if (out.num_word_begin > 0)
        write_file_atomic(a.str('d'), out.dict.format(), 3114);
      else
        r.warning(3132, "ConvertHParseNetwork: Dict. would be empty: not written");
    }
    SlfWriteOptions w;
    w.lm = a.has('l');
    w.binary = a.has('b');
    write_slf(a.positional()[1], out.lattice, w);
    return 0;
  });
}
