// GNet: look at and check word networks (our tool, not HTK's).
//   GNet dot NET > net.dot              Graphviz drawing of an SLF or grammar
//   GNet check -d dict [-h hmmlist] NET words without pronunciation, units
//                                       without model (exit 1 if any)
// NET is an SLF file or an HParse grammar (compiled on the fly).
#include <algorithm>
#include <cstdio>
#include <vector>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "lattice/wordnet/dot.h"
#include "lattice/wordnet/grammar.h"
#include "lattice/wordnet/net_check.h"

using namespace ghtk;

namespace {

// An SLF starts with header fields (VERSION=, N=, ...); anything else is
// taken for a grammar.
Lattice load_network(const std::string& path) {
  std::string text = read_file(path, 3110, "GNet");
  size_t p = text.find_first_not_of(" \t\r\n");
  bool slf = p != std::string::npos &&
             (text.compare(p, 8, "VERSION=") == 0 || text.compare(p, 2, "N=") == 0 ||
              text.compare(p, 10, "UTTERANCE=") == 0 || text.compare(p, 7, "SUBLAT=") == 0 ||
              text[p] == '#');
  if (slf) return parse_slf(text, path);
  try {
    return compile_grammar(text, path).lattice;
  } catch (const GrammarError& e) {
    std::fprintf(stderr, "%s\n", e.caret().c_str());
    throw;
  }
}

}  // namespace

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
    const std::string& cmd = a.positional()[0];
    Lattice lat = load_network(a.positional()[1]);
    if (cmd == "dot") {
      r.print(format_dot(lat, base_name(a.positional()[1])));
      return 0;
    }
    if (cmd != "check") raise(3119, "GNet: unknown command " + cmd + " (dot, check)");
    if (!a.has('d')) raise(3119, "GNet: check needs a dictionary (-d)");
    Dictionary dict = Dictionary::load(a.str('d'));
    std::vector<std::string> models;
    if (a.has('h')) models = read_model_names(a.str('h'));
    NetCheck c = check_network(lat, &dict, a.has('h') ? &models : nullptr);
    r.print(format_check(c));
    return c.ok() ? 0 : 1;
  });
}
