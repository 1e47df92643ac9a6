// HDMan's driver: read the source dictionaries and their edit scripts
// (NAME.ded, in -e's directory or beside each source), the global script,
// word and phone lists; merge; write the dictionary, the -n phone list and
// the -l log, HTK 3.4.1's HDMan byte for byte.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/dict/dict_merge.h"

namespace ghtk {

struct HDManJob {
  DictMergeOptions merge;          // -m -o -i -j -t -b (and -l/-n flags)
  std::string comment_chars = "#"; // -a
  std::string script_dir;          // -e ("" = beside each file)
  std::string global_script;       // -g ("" = global.ded)
  std::map<int, int> head_skip;    // -h i j: source j (1-based) skips i lines
  std::string log_file;            // -l ("" = none)
  std::string phone_list_file;     // -n ("" = none)
  std::string defined_phones_file; // -p
  std::string word_list_file;      // -w
  std::string out_dict;
  std::vector<std::string> sources;
};

void run_hdman(const HDManJob& job, Reporter& rep);

}  // namespace ghtk
