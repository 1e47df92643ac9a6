#include "htkio/base/cmdline.h"

#include <cctype>
#include <cstdlib>
#include <iostream>
#include <boost/program_options.hpp>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace po = boost::program_options;

namespace ghtk {

namespace {

// A word of the argument stream, as HTK's NextArg() sees it.
struct Word {
  std::string text;
  bool quoted = false;  // from a quoted script word: always a string
};

enum class ArgKind { String, Int, Float, Switch };

bool num_head(const std::string& s) {
  if (s.empty()) return false;
  if (std::isdigit(static_cast<unsigned char>(s[0]))) return true;
  return (s[0] == '-' || s[0] == '+') && s.size() > 1 &&
         std::isdigit(static_cast<unsigned char>(s[1]));
}

ArgKind kind_of(const Word& w) {
  if (w.quoted) return ArgKind::String;
  if (num_head(w.text)) {
    char* end = nullptr;
    std::strtod(w.text.c_str(), &end);
    if (*end == '\0') return w.text.find('.') == std::string::npos ? ArgKind::Int : ArgKind::Float;
  }
  if (!w.text.empty() && w.text[0] == '-') return ArgKind::Switch;
  return ArgKind::String;
}

bool fits(char type, ArgKind k) {
  switch (type) {
    case 'i': return k == ArgKind::Int;
    case 'f': return k == ArgKind::Int || k == ArgKind::Float;
    default: return k == ArgKind::String;
  }
}

const char* type_name(char type) {
  return type == 'i' ? "Int" : type == 'f' ? "Float" : "String";
}

// -T (trace) is accepted by every tool, as in HTK.
const OptionSpec kTraceOption = {'T', "i", "N", "Set trace flags to N", "0"};

const OptionSpec* find_option(const ToolSpec& spec, char letter) {
  for (const auto& o : spec.options)
    if (o.letter == letter) return &o;
  return letter == 'T' ? &kTraceOption : nullptr;
}

// Groups the words into HTK option occurrences and positional words, in
// the form Boost.Program_options stores ("@" holds positional words).
std::vector<po::option> group_words(const ToolSpec& spec, const std::vector<Word>& words,
                                    size_t* first_positional) {
  std::vector<po::option> out;
  size_t i = 0;
  while (i < words.size() && kind_of(words[i]) == ArgKind::Switch) {
    const std::string& sw = words[i].text;
    const OptionSpec* o = sw.size() == 2 ? find_option(spec, sw[1]) : nullptr;
    if (!o)
      raise(spec.unknown_switch_code,
            strf("%s: Unknown switch %s", spec.name.c_str(), sw.c_str() + 1));
    ++i;
    po::option opt(std::string(1, o->letter), {});
    bool optional = false;
    for (char t : o->types) {
      if (t == '|') {
        optional = true;
        continue;
      }
      if (i >= words.size() || !fits(t, kind_of(words[i]))) {
        if (optional) break;
        if (i >= words.size())
          raise(5020, strf("ArgError: %s arg requested but no args left", type_name(t)));
        raise(5021, strf("ArgError: %s arg requested but next is %s", type_name(t),
                         words[i].text.c_str()));
      }
      opt.value.push_back(words[i++].text);
    }
    out.push_back(opt);
  }
  *first_positional = i;
  return out;
}

}  // namespace

int exit_status(int code) {
  const int status = std::abs(code) % 256;
  return status == 0 ? 1 : status;
}

OptionSpec standard_option(char letter) {
  switch (letter) {
    case 'B': return {'B', "", "", "Save HMMs/transforms as binary", "off"};
    case 'F': return {'F', "s", "fmt", "Set source data format to fmt", "as config"};
    case 'G': return {'G', "s", "fmt", "Set source label format to fmt", "as config"};
    case 'H': return {'H', "s", "mmf", "Load HMM macro file mmf", ""};
    case 'I': return {'I', "s", "mlf", "Load master label file mlf", ""};
    case 'L': return {'L', "s", "dir", "Set input label (or net) dir", "current"};
    case 'M': return {'M', "s", "dir", "Dir to write HMM macro files", "current"};
    case 'O': return {'O', "s", "fmt", "Set target data format to fmt", "as config"};
    case 'P': return {'P', "s", "fmt", "Set target label format to fmt", "as config"};
    case 'Q': return {'Q', "", "", "Print command summary info", "off"};
    case 'T': return {'T', "i", "N", "Set trace flags to N", "0"};
    case 'X': return {'X', "s", "ext", "Set input label (or net) file ext", "lab"};
    default: break;
  }
  raise(5000, strf("standard_option: no standard option -%c", letter));
}

OptionSpec thread_option() {
  return {'N', "i", "n", "Use n threads (GraspHTK)", "1"};
}

int thread_count(const Args& a, int max) {
  if (a.has('N')) return static_cast<int>(a.checked_int('N', 1, max));
  const long n = a.config().int_or(a.spec().name, "NUMTHREADS", 1);
  if (n < 1 || n > max)
    raise(5022, strf("thread_count: NUMTHREADS = %ld out of range [1..%d]", n, max));
  return static_cast<int>(n);
}

bool Args::has(char l) const { return last(l) != nullptr; }

std::vector<const OptionValue*> Args::all(char l) const {
  std::vector<const OptionValue*> v;
  for (const auto& o : options_)
    if (o.letter == l) v.push_back(&o);
  return v;
}

const OptionValue* Args::last(char l) const {
  for (auto it = options_.rbegin(); it != options_.rend(); ++it)
    if (it->letter == l) return &*it;
  return nullptr;
}

std::string Args::str(char l, size_t i) const {
  const OptionValue* o = last(l);
  if (!o || i >= o->values.size())
    raise(5020, strf("ArgError: option -%c has no argument %zu", l, i + 1));
  return o->values[i];
}

long Args::integer(char l, size_t i) const {
  std::string s = str(l, i);
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 0);
  if (*end) raise(5090, strf("GetIntArg: Integer Argument %s", s.c_str()));
  return v;
}

double Args::real(char l, size_t i) const {
  std::string s = str(l, i);
  auto v = parse_double(s);
  if (!v) raise(5090, strf("GetFltArg: Float Argument %s", s.c_str()));
  return *v;
}

long Args::checked_int(char l, long lo, long hi) const {
  long v = integer(l);
  if (v < lo || v > hi)
    raise(5022, strf("GetChkedInt: %ld out of range in option -%c [%ld..%ld]", v, l, lo, hi));
  return v;
}

double Args::checked_real(char l, double lo, double hi) const {
  double v = real(l);
  if (v < lo || v > hi)
    raise(5022, strf("GetChkedFlt: %g out of range in option -%c [%g..%g]", v, l, lo, hi));
  return v;
}

long htk_checked_int(const OptionValue& o, long lo, long hi, size_t i) {
  const long v = *parse_long(o.values.at(i));  // the parser checked it is an integer
  if (v < lo || v > hi)
    raise(5022, strf("GetChkedInt: Integer arg out of range in %c option", o.letter));
  return v;
}

double htk_checked_flt(const OptionValue& o, double lo, double hi, size_t i) {
  const double v = *parse_double(o.values.at(i));
  if (v < lo || v > hi)
    raise(5022, strf("GetChkedFlt: Float arg out of range in %c option", o.letter));
  return v;
}

std::string Args::str_or(char l, const std::string& d) const { return has(l) ? str(l) : d; }
long Args::int_or(char l, long d) const { return has(l) ? integer(l) : d; }
double Args::real_or(char l, double d) const { return has(l) ? real(l) : d; }

std::vector<std::string> read_script_file(const std::string& path) {
  std::string text;
  try {
    text = read_file(path, 5010, "SetScriptFile");
  } catch (HtkError&) {
    raise(5010, strf("SetScriptFile: Cannot open script file %s", path.c_str()));
  }
  std::vector<std::string> words;
  size_t i = 0;
  while (true) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size()) break;
    char q = text[i];
    if (q == '\'' || q == '"') {
      size_t end = text.find(q, i + 1);
      if (end == std::string::npos)
        raise(5051, strf("ScriptWord: Closing quote missing in script file %s", path.c_str()));
      words.push_back(text.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      words.push_back(text.substr(i, j - i));
      i = j;
    }
  }
  return words;
}

Args parse_args(const ToolSpec& spec, const std::vector<std::string>& argv) {
  Args a;
  a.spec_ = &spec;
  // HShell's InitShell: -A -C -D -S -V wherever they stand, the config
  // files and the script files; the rest of the words are the tool's.
  std::vector<Word> words;
  std::vector<std::string> scripts;
  auto init_shell = [&]() {
    if (const char* env = std::getenv("HCONFIG")) a.config_.load_file(env);
    for (size_t i = 0; i < argv.size(); ++i) {
      const std::string& w = argv[i];
      if (w == "-A") {
        a.echo_ = true;
      } else if (w == "-C") {
        if (++i >= argv.size()) raise(5020, "InitShell: Config file name expected");
        try {
          a.config_.load_file(argv[i]);
        } catch (HtkError& e) {
          e.wrap(5020, "InitShell: ReadConfigFile failed on file " + argv[i]);
          throw;
        }
      } else if (w == "-S") {
        if (++i >= argv.size()) raise(5020, "InitShell: Script file name expected");
        if (!file_exists(argv[i]))
          throw HtkError(5010, "SetScriptFile: Cannot open script file " + argv[i])
              .wrap(5020, "InitShell: SetScriptFile failed on file " + argv[i]);
        scripts.push_back(argv[i]);
      } else if (w == "-V") {
        a.version_ = true;
      } else if (w == "-D") {
        a.show_config_ = true;
      } else {
        words.push_back({w, false});
      }
    }
  };
  try {
    init_shell();
  } catch (HtkError& e) {
    // Each HTK tool reports its InitShell failure with its own number
    // (HList 1100, HVite 3200, ...: the unknown-switch code less 19).
    e.wrap(spec.unknown_switch_code - 19, spec.name + ": InitShell failed");
    throw;
  }
  // HTK reads script words as it needs them, after InitShell.
  for (const auto& s : scripts)
    for (auto& w : read_script_file(s)) words.push_back({std::move(w), false});

  // The tool's own options through Boost.Program_options.
  po::options_description desc;
  std::vector<OptionSpec> known = spec.options;
  if (!find_option(spec, 'T') || find_option(spec, 'T') == &kTraceOption) known.push_back(kTraceOption);
  for (const auto& o : known)
    desc.add_options()(std::string(1, o.letter).c_str(),
                       po::value<std::vector<std::string>>()->multitoken()->zero_tokens());
  size_t first_positional = 0;
  std::vector<po::option> grouped = group_words(spec, words, &first_positional);
  // The words after the options (with a long -S list, most of them) are
  // taken as they are: through Boost each would cost a few hundred bytes.
  a.positional_.reserve(words.size() - first_positional);
  for (size_t i = first_positional; i < words.size(); ++i) {
    a.positional_switch_.push_back(kind_of(words[i]) == ArgKind::Switch);
    a.positional_.push_back(std::move(words[i].text));
  }
  po::parsed_options parsed(&desc);
  parsed.options = grouped;
  po::variables_map vm;
  po::store(parsed, vm);
  for (const auto& o : parsed.options) a.options_.push_back({o.string_key[0], o.value});
  if (a.has('T')) a.trace_ = static_cast<int>(a.integer('T'));
  return a;
}

std::string usage_text(const ToolSpec& spec) {
  std::string out = "\nUSAGE: " + spec.synopsis + "\n\n";
  out += strf(" %-45s%s\n\n", "Option", "Default");
  auto line = [&](char l, const std::string& mv, const std::string& help, const std::string& d) {
    std::string row = strf(" -%c %-4s %-37s", l, mv.c_str(), help.c_str());
    // A long description still keeps a space before the default.
    if (!d.empty() && row.back() != ' ') row += ' ';
    row += d;
    while (!row.empty() && row.back() == ' ') row.pop_back();
    out += row + "\n";
  };
  std::vector<const OptionSpec*> tool_opts, std_opts;
  for (const auto& o : spec.options)
    (std::isupper(static_cast<unsigned char>(o.letter)) ? std_opts : tool_opts).push_back(&o);
  for (auto* o : tool_opts) line(o->letter, o->metavar, o->help, o->dflt);
  // Standard options in HTK's PrintStdOpts order, with -A -C -D -S -V.
  const std::string order = "ABCDEFGHIJKLMOPQSTVX";
  for (char l : order) {
    if (l == 'A') { line('A', "", "Print command line arguments", "off"); continue; }
    if (l == 'C') { line('C', "cf", "Set config file to cf", "default"); continue; }
    if (l == 'D') { line('D', "", "Display configuration variables", "off"); continue; }
    if (l == 'S') { line('S', "f", "Set script file to f", "none"); continue; }
    if (l == 'V') { line('V', "", "Print version information", "off"); continue; }
    if (l == 'T' && find_option(spec, 'T') == &kTraceOption) {
      line('T', "N", "Set trace flags to N", "0");
      continue;
    }
    for (auto* o : std_opts)
      if (o->letter == l) line(o->letter, o->metavar, o->help, o->dflt);
  }
  // A tool's own upper-case options that are not HTK standard ones.
  for (auto* o : std_opts)
    if (order.find(o->letter) == std::string::npos) line(o->letter, o->metavar, o->help, o->dflt);
  out += spec.usage_notes;
  out += "\n";
  return out;
}

int run_tool(int argc, char** argv, const ToolSpec& spec,
             const std::function<int(Args&, Reporter&)>& body) {
  std::vector<std::string> words(argv + 1, argv + argc);
  // HTK names the program as it was invoked (argv[0]) in warnings and in
  // "Terminating program".
  const std::string program = argc > 0 ? argv[0] : spec.name;
  Reporter rep(program, stdout);
  try {
    // No arguments: HTK's usage. --help (a word no HTK option can be) too.
    if (words.empty() || (words.size() == 1 && words[0] == "--help")) {
      std::fputs(usage_text(spec).c_str(), stdout);
      return 0;
    }
    // -A echoes the command line before anything can fail.
    for (const auto& w : words)
      if (w == "-A") {
        for (int i = 0; i < argc; ++i) std::printf("%s ", argv[i]);
        std::printf("\n");
        std::fflush(stdout);
        break;
      }
    Args args = parse_args(spec, words);
    rep.set_trace(args.trace());
    if (args.show_config()) std::fputs(args.config().print().c_str(), stdout);
    int rc = 0;
    if (!(args.positional().empty() && args.options().empty() && args.info_printed()))
      rc = body(args, rep);
    // HTK lists the configuration again at exit, with the entries it used.
    if (args.show_config()) std::fputs(args.config().print().c_str(), stdout);
    if (args.show_version())
      std::printf("\nGraspHTK Version Information\n%-10s %-10s : HTK 3.4.1 compatible\n",
                  spec.name.c_str(), "0.1");
    std::fflush(stdout);
    return rc;
  } catch (const HtkError& e) {
    std::fflush(stdout);
    std::fputs(format_fatal(e, program).c_str(), stderr);
    return exit_status(e.code());
  } catch (const std::bad_alloc&) {
    std::fflush(stdout);
    std::fprintf(stderr, "  ERROR [+5000]  %s: out of memory\n FATAL ERROR - Terminating program %s\n",
                 spec.name.c_str(), program.c_str());
    return exit_status(5000);
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "  ERROR [+5000]  %s: %s\n FATAL ERROR - Terminating program %s\n",
                 spec.name.c_str(), e.what(), program.c_str());
    return exit_status(5000);
  }
}

}  // namespace ghtk
