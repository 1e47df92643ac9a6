// HLEd edit scripts: one command per line (two-letter names such as CH,
// DE, ME, or HTK's old one-letter forms), its label arguments to the end
// of the line, '#' comment lines. Read with HTK's own scanning rules, so a
// script HTK rejects (or reads oddly) is treated the same way.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace ghtk {

enum class EdOp {
  Replace, Change, Find, Merge, Delete, DefContext, TriStrip, SentBound, Expand, FillGaps,
  Sort, WordBound, NonBound, LeftCtx, RightCtx, TriCtx, SetLevel, DelLevel, SplitLevels,
  InsertSil
};

struct EditCmd {
  EdOp op;
  std::vector<std::string> args;
  int level = 0;       // ML / DL: the level argument (1..99), 0 for DL without one
  int find_index = -1; // FI: its accumulator
};

struct Context {
  std::string name;
  std::vector<std::string> labels;
};

struct EditScript {
  std::vector<EditCmd> cmds;       // the commands executed for each label list
  std::vector<Context> contexts;   // DC definitions, newest first (HTK's lookup order)
  std::vector<std::string> word_bounds;     // WB
  std::vector<std::string> non_bounds;      // NB
  std::optional<std::string> sent_marker;   // SB
  bool split_levels = false;       // SP: write each level as an alternative
  bool sort_first = false;         // SO before any edit: sort on loading
  int num_finds = 0;
  // The context's labels; throws HtkError 1230 when it is not defined.
  const std::vector<std::string>& context(const std::string& name) const;
};

// Parses a script. origin names the file in errors (HtkError 1230/1231,
// with HTK's "line L/col C/char N in file" positions).
EditScript parse_edit_script(const std::string& text, const std::string& origin);

}  // namespace ghtk
