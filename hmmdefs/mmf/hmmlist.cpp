#include "hmmdefs/mmf/hmmlist.h"

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {

std::vector<HmmListEntry> parse_hmm_list(const std::string& text, const std::string& origin) {
  std::vector<HmmListEntry> out;
  size_t line_start = 0;
  int line_no = 0;
  while (line_start < text.size()) {
    size_t line_end = text.find('\n', line_start);
    if (line_end == std::string::npos) line_end = text.size();
    std::string_view line(text.data() + line_start, line_end - line_start);
    ++line_no;
    std::vector<std::string> names;
    size_t pos = 0;
    try {
      while (auto s = parse_string(line, pos)) names.push_back(*s);
    } catch (HtkError& e) {
      e.wrap(7060, strf("InitHMMSet: bad name in line %d of %s", line_no, origin.c_str()));
      throw;
    }
    if (names.size() > 2)
      raise(7060, strf("InitHMMSet: Expected newline after %d'th HMM (line %d of %s)",
                       static_cast<int>(out.size()) + 1, line_no, origin.c_str()));
    if (names.size() == 1) out.push_back({names[0], names[0]});
    if (names.size() == 2) out.push_back({names[0], names[1]});
    line_start = line_end + 1;
  }
  return out;
}

std::vector<HmmListEntry> read_hmm_list(const std::string& path) {
  return parse_hmm_list(read_source_file(path, 7010, "InitHMMSet: Can't open list file"), path);
}

std::string format_hmm_list(const HmmSet& hs) {
  std::string out;
  for (const MacroEntry* m : hs.table_order()) {
    if (m->type != 'l') continue;
    // HTK writes list names with its escape-only rule (no quotes).
    out += rewrite_string(m->name);
    if (m->hmm->nuse > 0 && m->hmm->name != m->name) out += " " + rewrite_string(m->hmm->name);
    out += "\n";
  }
  return out;
}

void save_hmm_list(const HmmSet& hs, const std::string& path) {
  write_file_atomic(path, format_hmm_list(hs), 7011, "SaveHMMList: Cannot create HMM list file");
}

}  // namespace ghtk
