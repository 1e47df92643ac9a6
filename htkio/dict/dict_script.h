// HDMan edit scripts: one command a line, its arguments to the end of the
// line, '#' comment lines; the commands of HTK 3.4.1's HDMan (HDMan -Q).
// A source dictionary's script (NAME.ded) edits its words as they are read;
// the global script (global.ded or -g) edits the merged words.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace ghtk {

// In HTK's table order (its trace prints the names from it).
enum class DictOp { UW, UP, LW, LP, DW, DD, FW, DC, RP, CR, MP, SP, DP, DS, LC, RC, TC, AS, RS, RW, IR };

const char* dict_op_name(DictOp op);

struct DictCmd {
  DictOp op;
  std::vector<std::string> args;
};

struct DictScript {
  std::vector<DictCmd> cmds;                      // every command but DC and IR, in order
  std::vector<std::vector<std::string>> contexts;  // DC: name, then its phones
  bool raw_input = false;                         // IR
  // UW/LW of a source script: applied to the words as they are read (so
  // the sort order holds); the last one given wins.
  std::optional<DictOp> input_case;
  // The phones of context set name (DC), nullptr if none.
  const std::vector<std::string>* context(const std::string& name) const;
};

// Parses a script; origin names the file in errors (HtkError 1450/1430).
DictScript parse_dict_script(const std::string& text, const std::string& origin, bool is_input);

// HDMan's trace of a script (-T 040): "Script NAME" then one line a command.
std::string describe_dict_script(const DictScript& s, const std::string& name);

}  // namespace ghtk
