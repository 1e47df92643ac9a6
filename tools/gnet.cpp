#include "tools/gnet.h"

#include <cstdio>
#include <vector>

#include "hmmdefs/mmf/hmmlist.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"
#include "lattice/wordnet/dot.h"
#include "lattice/wordnet/grammar.h"
#include "lattice/wordnet/net_check.h"

namespace ghtk {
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

int run_gnet(const GNetJob& job, Reporter& r) {
  Lattice lat = load_network(job.network);
  if (job.command == "dot") {
    r.print(format_dot(lat, base_name(job.network)));
    return 0;
  }
  if (job.command != "check") raise(3119, "GNet: unknown command " + job.command + " (dot, check)");
  if (job.dict_file.empty()) raise(3119, "GNet: check needs a dictionary (-d)");
  Dictionary dict = Dictionary::load(job.dict_file);
  std::vector<std::string> models;
  if (!job.hmm_list.empty())
    for (const HmmListEntry& e : read_hmm_list(job.hmm_list)) models.push_back(e.logical);
  NetCheck c = check_network(lat, &dict, job.hmm_list.empty() ? nullptr : &models);
  r.print(format_check(c));
  return c.ok() ? 0 : 1;
}

}  // namespace ghtk
