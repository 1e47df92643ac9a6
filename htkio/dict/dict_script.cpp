#include "htkio/dict/dict_script.h"

#include <cstring>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/base/text_source.h"

namespace ghtk {
namespace {

const char* const kNames[] = {"UW", "UP", "LW", "LP", "DW", "DD", "FW", "DC", "RP", "CR", "MP",
                              "SP", "DP", "DS", "LC", "RC", "TC", "AS", "RS", "RW", "IR"};
constexpr int kMaxArgs = 100;
constexpr int kMaxContexts = 20;

std::optional<DictOp> read_cmd(TextSource& src) {
  src.skip_comment();
  auto word = src.read_string();
  if (!word) return std::nullopt;
  src.skip_white();
  for (int i = 0; i < static_cast<int>(std::size(kNames)); ++i)
    if (*word == kNames[i]) return static_cast<DictOp>(i);
  raise(1450, "ReadCmd: Invalid Command <" + *word + "> in file " + src.origin());
}

std::vector<std::string> read_args(TextSource& src) {
  std::vector<std::string> out;
  while (true) {
    src.skip_white();
    if (src.was_newline) break;
    auto s = src.read_string();
    if (!s) break;
    if (out.size() == kMaxArgs) raise(1430, "ReadIdList: MAXARGS exceeded");
    out.push_back(*s);
  }
  return out;
}

// HDMan's argument counts, checked as the script is read.
void check_args(const DictCmd& c) {
  const std::string name = dict_op_name(c.op);
  const size_t n = c.args.size();
  auto fail = [](const std::string& msg) { raise(1450, "ReadScript: " + msg); };
  switch (c.op) {
    case DictOp::DW: case DictOp::FW: case DictOp::RP: case DictOp::RW: case DictOp::MP:
    case DictOp::SP: case DictOp::DP: case DictOp::DD: case DictOp::AS:
      if (n == 0) fail("Command " + name + " with too few args");
      break;
    case DictOp::CR:
      if (n != 4) fail("CR command must have 4 args");
      break;
    case DictOp::DS: case DictOp::RS: case DictOp::LC: case DictOp::RC:
      if (n > 1) fail("Command " + name + " has too many args");
      break;
    case DictOp::TC:
      if (n > 2) fail("TC command has too many args");
      break;
    case DictOp::UW: case DictOp::LW: case DictOp::UP: case DictOp::LP:
      if (n > 0) fail(name + " command has too many args");
      break;
    default: break;
  }
}

}  // namespace

const char* dict_op_name(DictOp op) { return kNames[static_cast<int>(op)]; }

const std::vector<std::string>* DictScript::context(const std::string& name) const {
  for (const auto& c : contexts)
    if (!c.empty() && c[0] == name) return &c;
  return nullptr;
}

DictScript parse_dict_script(const std::string& text, const std::string& origin, bool is_input) {
  DictScript sc;
  TextSource src(text, origin);
  while (auto op = read_cmd(src)) {
    if (*op == DictOp::DC) {
      if (sc.contexts.size() == kMaxContexts) raise(1430, "ReadScript: MAXCONS exceeded");
      sc.contexts.push_back(read_args(src));
      continue;
    }
    if (*op == DictOp::IR) {
      sc.raw_input = true;
      continue;
    }
    DictCmd cmd{*op, read_args(src)};
    check_args(cmd);
    if (is_input && (*op == DictOp::UW || *op == DictOp::LW)) sc.input_case = *op;
    sc.cmds.push_back(std::move(cmd));
  }
  return sc;
}

namespace {

std::string id_list(const std::vector<std::string>& v, size_t from) {
  std::string s;
  for (size_t i = from; i < v.size(); ++i) s += " " + v[i];
  return s;
}

std::string describe_cmd(const DictCmd& c) {
  const auto& a = c.args;
  const std::string first = a.empty() ? "" : a[0];
  switch (c.op) {
    case DictOp::UW: return "Change Words to Upper Case";
    case DictOp::UP: return "Change Phones to Upper Case";
    case DictOp::LW: return "Change Words to Lower Case";
    case DictOp::LP: return "Change Phones to Lower Case";
    case DictOp::DW: return "Delete Defs For Words [" + id_list(a, 0) + "]";
    case DictOp::DS: return "Delete Mult Prons from Source [" + first + "]";
    case DictOp::DD: return "Delete Def For " + first + " = " + id_list(a, 1);
    case DictOp::FW: return "Make Function Word Specific Defs [" + id_list(a, 0) + "]";
    case DictOp::RP: return "Replace Phones [" + id_list(a, 1) + "] by " + first;
    case DictOp::RW: return "Replace Words [" + id_list(a, 1) + "] by " + first;
    case DictOp::CR:
      return "Replace Phone " + a[2] + " in context " + a[1] + "_" + a[3] + " by " + first;
    case DictOp::MP: return "Merge   [" + id_list(a, 1) + "] to " + first;
    case DictOp::SP: return "Split " + first + " to [" + id_list(a, 1) + "]";
    case DictOp::AS: return "Append Silences [" + id_list(a, 0) + "]";
    case DictOp::RS: return "Remove stress marks (mode " + first + ")";
    case DictOp::DP: return "Delete Phones [" + id_list(a, 0) + "]";
    case DictOp::LC: return "Left Context [" + id_list(a, 0) + "]";
    case DictOp::RC: return "Right Context [" + id_list(a, 0) + "]";
    case DictOp::TC: return "Triphonise [" + id_list(a, 0) + "]";
    default: return "";
  }
}

}  // namespace

std::string describe_dict_script(const DictScript& s, const std::string& name) {
  std::string out = "Script " + name + "\n";
  int j = 0;
  if (s.raw_input) out += strf("%2d. Raw input mode\n", ++j);
  for (const DictCmd& c : s.cmds) out += strf("%2d. ", ++j) + describe_cmd(c) + "\n";
  if (!s.contexts.empty()) {
    out += "Contexts:\n";
    for (size_t i = 0; i < s.contexts.size(); ++i) {
      const auto& c = s.contexts[i];
      out += strf("%2d. %s = ", static_cast<int>(i) + 1, c.empty() ? "" : c[0].c_str()) +
             id_list(c, 1) + "\n";
    }
  }
  return out;
}

}  // namespace ghtk
