// HLEd script reading. HTK reads a script as a character stream: a command
// word, then label words until the end of its line; a command that takes no
// labels leaves the rest of its line to be read as further commands.
#include "transcription/editing/edit_script.h"

#include <cctype>
#include <cstring>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/base/text_source.h"

namespace ghtk {

const std::vector<std::string>& EditScript::context(const std::string& name) const {
  for (const Context& c : contexts)
    if (c.name == name) return c.labels;
  raise(1230, "GetContext: Context " + name + " not defined by DC command");
}

namespace {

using Source = TextSource;

struct CmdName {
  const char* two;
  char one;  // HTK's old single-letter form, 0 if none
  EdOp op;
};
const CmdName kCmds[] = {
    {"RE", 'R', EdOp::Replace},    {"CH", 'C', EdOp::Change},      {"FI", 'F', EdOp::Find},
    {"ME", 'M', EdOp::Merge},      {"DE", 'D', EdOp::Delete},      {"DC", 'X', EdOp::DefContext},
    {"IT", 'Z', EdOp::TriStrip},   {"SB", 'B', EdOp::SentBound},   {"EX", 'E', EdOp::Expand},
    {"FG", 'I', EdOp::FillGaps},   {"SO", 'S', EdOp::Sort},        {"WB", 'W', EdOp::WordBound},
    {"NB", 'V', EdOp::NonBound},   {"LC", 'L', EdOp::LeftCtx},     {"RC", 'G', EdOp::RightCtx},
    {"TC", 'T', EdOp::TriCtx},     {"ML", 'Y', EdOp::SetLevel},    {"DL", 0, EdOp::DelLevel},
    {"SP", 0, EdOp::SplitLevels},  {"IS", 0, EdOp::InsertSil},
};

// A command is named by its first character and, when alphanumeric, its
// second ("DELETE" is DE, "D" the old form of DE).
std::optional<EdOp> read_cmd(Source& src) {
  src.skip_comment();
  src.skip_white();
  auto word = src.read_string();
  if (!word) return std::nullopt;
  char c0 = word->empty() ? '\0' : (*word)[0];
  char c1 = word->size() > 1 && std::isalnum(static_cast<unsigned char>((*word)[1])) ? (*word)[1] : ' ';
  for (const CmdName& n : kCmds) {
    if (c1 == ' ' ? n.one == c0 && c0 != 0 : (n.two[0] == c0 && n.two[1] == c1)) return n.op;
  }
  raise(1230, strf("ReadCmd: Unknown command %c%c at %s", c0, c1, src.position().c_str()));
}

std::optional<std::string> read_label(Source& src) {
  src.skip_white();
  if (src.was_newline) return std::nullopt;
  auto s = src.read_string();
  if (!s) raise(1230, "ReadLabId: string arg expected at " + src.position());
  return s;
}

std::vector<std::string> read_labels(Source& src) {
  std::vector<std::string> out;
  while (auto s = read_label(src)) out.push_back(*s);
  return out;
}

// "1".."99" as HTK's preset level numbers; anything else is 0.
int level_number(const std::string& s) {
  auto v = parse_long(s);
  if (!v || *v < 1 || *v > 99 || std::to_string(*v) != s) return 0;
  return static_cast<int>(*v);
}

}  // namespace

EditScript parse_edit_script(const std::string& text, const std::string& origin) {
  EditScript sc;
  Source src(text, origin);
  while (auto op = read_cmd(src)) {
    switch (*op) {
      case EdOp::DefContext: {
        auto name = read_label(src);
        auto labels = read_labels(src);
        if (name) sc.contexts.insert(sc.contexts.begin(), Context{*name, labels});
        continue;
      }
      case EdOp::WordBound:
      case EdOp::NonBound: {
        bool wb = *op == EdOp::WordBound;
        auto& list = wb ? sc.word_bounds : sc.non_bounds;
        if (list.size() == 10)
          raise(1231, std::string("ReadScript: too many ") + (wb ? "W" : "V") + " commands");
        if (auto id = read_label(src)) list.push_back(*id);
        continue;
      }
      case EdOp::SentBound: sc.sent_marker = read_label(src); continue;
      case EdOp::SplitLevels: sc.split_levels = true; continue;
      case EdOp::Sort:
        if (sc.cmds.empty()) {
          sc.sort_first = true;
          continue;
        }
        break;
      default: break;
    }
    EditCmd cmd{*op, {}};
    auto need = [&](bool ok, const char* msg) {
      if (!ok) raise(1230, std::string("ReadScript: ") + msg + " at " + src.position());
    };
    switch (*op) {
      case EdOp::Delete:
      case EdOp::Replace:
      case EdOp::Merge: cmd.args = read_labels(src); break;
      case EdOp::Change:
        cmd.args = read_labels(src);
        need(cmd.args.size() == 4, "CH must have 4 arguments");
        break;
      case EdOp::Find:
        cmd.args = read_labels(src);
        need(cmd.args.size() == 3, "FI must have 3 args");
        cmd.find_index = sc.num_finds++;
        break;
      case EdOp::LeftCtx:
      case EdOp::RightCtx:
        cmd.args = read_labels(src);
        need(cmd.args.size() <= 1, "LC/RC command has too many args");
        break;
      case EdOp::TriCtx:
        cmd.args = read_labels(src);
        need(cmd.args.size() <= 2, "TC command has too many args");
        break;
      case EdOp::FillGaps:
        cmd.args = read_labels(src);
        need(cmd.args.size() == 1, "FG must have 1 arg");
        break;
      case EdOp::InsertSil:
        cmd.args = read_labels(src);
        need(cmd.args.size() == 2, "IS must have 2 args");
        break;
      case EdOp::SetLevel:
        cmd.args = read_labels(src);
        need(cmd.args.size() == 1 && (cmd.level = level_number(cmd.args[0])) > 0,
             "ML must have 1 arg between 1 and 99");
        break;
      case EdOp::DelLevel:
        cmd.args = read_labels(src);
        need(cmd.args.size() <= 1, "DL can have at most 1 arg");
        if (cmd.args.size() == 1)
          need((cmd.level = level_number(cmd.args[0])) > 0, "DL arg must be between 1 and 99");
        break;
      default: break;  // SO, EX, IT take no arguments
    }
    sc.cmds.push_back(std::move(cmd));
  }
  return sc;
}

}  // namespace ghtk
