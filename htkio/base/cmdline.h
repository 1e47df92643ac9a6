// HTK command-line conventions on top of Boost.Program_options.
//
// Like HTK's HShell: -A -C -D -S -V are standard and may stand anywhere;
// tool options are single letters, each with a fixed list of typed
// arguments, some optional (taken only when the next word has the right
// type, as HTK's NextArg() decides: "-5" is a number, "-x" a switch,
// quoted words are strings); the first word that is not a switch ends the
// options; -S script words follow the command-line words.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/base/report.h"

namespace ghtk {

struct OptionSpec {
  char letter;
  // One character per argument: 's' string, 'i' integer, 'f' float
  // (accepts integers). Arguments after a '|' are optional: "f|ii" is
  // HERest's "-t f [i l]".
  std::string types;
  std::string metavar;  // shown in the usage text, e.g. "f [i l]"
  std::string help;
  std::string dflt;     // shown in the Default column
};

struct ToolSpec {
  std::string name;                 // "HList"
  std::string synopsis;             // "HList [options] file ..."
  std::vector<OptionSpec> options;  // tool options, in usage order
  int unknown_switch_code = 1;      // HTK's code for "Unknown switch" (HList 1119)
  // Extra text printed after the options in the usage (e.g. config notes).
  std::string usage_notes;
};

// Standard options described once, picked by letter (HTK's PrintStdOpts
// letters: B E F G H I J K L M O P Q S T X ...). The tool still handles
// them; these only give argument types and usage lines.
OptionSpec standard_option(char letter);

// GraspHTK's thread count, the same in every tool that runs threads
// (HCopy, HERest, HVite): -N n (a letter no HTK tool uses), else the
// config variable NUMTHREADS, else 1. The output is the same for any n.
OptionSpec thread_option();

// One parsed option occurrence.
struct OptionValue {
  char letter;
  std::vector<std::string> values;
};

class Args {
 public:
  const ToolSpec& spec() const { return *spec_; }
  const std::vector<OptionValue>& options() const { return options_; }
  const std::vector<std::string>& positional() const { return positional_; }
  // Moves the positional words out (a tool with a long -S list keeps one
  // copy of it, not two); positional() is empty afterwards.
  std::vector<std::string> take_positional() {
    std::vector<std::string> out;
    out.swap(positional_);
    return out;
  }
  // Whether positional word i looks like an option (HTK: a SWITCHARG after
  // the options, which tools reject where they expect a file name).
  bool positional_is_switch(size_t i) const { return positional_switch_.at(i); }
  const Config& config() const { return config_; }
  Config& config() { return config_; }

  bool has(char letter) const;
  // All occurrences of a letter, in order.
  std::vector<const OptionValue*> all(char letter) const;
  // The last occurrence, or nullptr.
  const OptionValue* last(char letter) const;
  // Typed value i of the last occurrence (HTK: a later option overrides).
  std::string str(char letter, size_t i = 0) const;
  long integer(char letter, size_t i = 0) const;
  double real(char letter, size_t i = 0) const;
  // Integer option checked against [lo, hi], HTK's GetChkedInt error.
  long checked_int(char letter, long lo, long hi) const;
  double checked_real(char letter, double lo, double hi) const;
  // Value or default.
  std::string str_or(char letter, const std::string& d) const;
  long int_or(char letter, long d) const;
  double real_or(char letter, double d) const;

  int trace() const { return trace_; }
  bool echo_command() const { return echo_; }
  bool show_version() const { return version_; }
  bool show_config() const { return show_config_; }
  // True when -A/-D/-V printed something (HTK's InfoPrinted()).
  bool info_printed() const { return echo_ || version_ || show_config_; }

 private:
  friend Args parse_args(const ToolSpec&, const std::vector<std::string>&);
  const ToolSpec* spec_ = nullptr;
  std::vector<OptionValue> options_;
  std::vector<std::string> positional_;
  std::vector<bool> positional_switch_;
  Config config_;
  int trace_ = 0;
  bool echo_ = false, version_ = false, show_config_ = false;
};

// HTK's GetChkedInt / GetChkedFlt on value i of one option occurrence,
// with HTK's own messages (HtkError 5022 "... arg out of range in X option").
long htk_checked_int(const OptionValue& o, long lo, long hi, size_t i = 0);
double htk_checked_flt(const OptionValue& o, double lo, double hi, size_t i = 0);

// The thread count thread_option() sets, or NUMTHREADS: 5022 outside
// [1..max].
int thread_count(const Args& a, int max);

// Parses argv (argv[0] excluded). Reads -C configs (after $HCONFIG) and
// -S scripts. Throws HtkError on unknown switches, missing or mistyped
// arguments, unreadable config or script files.
Args parse_args(const ToolSpec& spec, const std::vector<std::string>& argv);

// The usage text: "USAGE: ..." then the option table as HTK lays it out.
std::string usage_text(const ToolSpec& spec);

// Reads an HTK script file: white-space separated words, ' or " quotes.
std::vector<std::string> read_script_file(const std::string& path);

// Runs a tool's body the HTK way: parses arguments, prints the usage and
// exits 0 when there are no arguments, echoes the command line for -A,
// prints the config for -D, catches HtkError and prints it as HTK does
// ("ERROR [+code] ..." and "FATAL ERROR - Terminating program TOOL") on
// stderr, returning exit_status of its code. body returns the exit status.
int run_tool(int argc, char** argv, const ToolSpec& spec,
             const std::function<int(Args&, Reporter&)>& body);

// The exit status of a fatal error, as HTK's: the error number modulo
// 256 (what the shell sees of exit(code)), but 1 where that would be 0.
int exit_status(int code);

}  // namespace ghtk
