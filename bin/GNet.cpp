// GNet: look at and check word networks (our tool, not HTK's).
//   GNet dot NET > net.dot              Graphviz drawing of an SLF or grammar
//   GNet check -d dict [-h hmmlist] NET words without pronunciation, units
//                                       without model (exit 1 if any)
// NET is an SLF file or an HParse grammar (compiled on the fly).
#include <algorithm>
#include <vector>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tools/gnet.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{"GNet",
                "GNet [options] dot|check network",
                {{'d', "s", "f", "dictionary for check", "none"},
                 {'h', "s", "f", "HMM list for check", "none"}},
                3119,
                "\n dot: Graphviz DOT on stdout; check: words missing from the dictionary,\n"
                " dictionary units missing from the HMM list (exit status 1 if any).\n"};
  // "GNet check -d dict net": HTK tools stop reading options at the first
  // plain word, so move the command next to the network argument.
  std::vector<char*> args(argv, argv + argc);
  if (argc > 2 && args[1][0] != '-') std::rotate(args.begin() + 1, args.begin() + 2, args.end() - 1);
  return run_tool(argc, args.data(), spec, [](Args& a, Reporter& r) {
    if (a.positional().size() != 2) raise(3119, "GNet: expected a command (dot, check) and a network");
    GNetJob job;
    job.command = a.positional()[0];
    job.network = a.positional()[1];
    job.dict_file = a.str_or('d', "");
    job.hmm_list = a.str_or('h', "");
    return run_gnet(job, r);
  });
}
