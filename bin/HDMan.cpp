// HDMan: prepare a pronunciation dictionary from sorted source
// dictionaries and edit scripts, as HTK 3.4.1's HDMan.
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tools/hdman.h"

using namespace ghtk;

namespace {

const char* kCommands =
    "\nHDMan Command Summary\n\n"
    "AS A B ...   - append silence models A, B, etc to each pronunciation\n"
    "CR X A Y B   - replace phone Y in the context of A_B by X (contexts: a\n"
    "               phone, '*' for any, or a set defined by DC)\n"
    "DC X A B ... - define set A B ... as context X\n"
    "DD X A B ... - delete definition for word X starting with phones A B ...\n"
    "DP A B C ... - delete any occurrences of phones A or B or C ...\n"
    "DS A         - delete prons from source A unless it is the only one\n"
    "DW X Y Z ... - delete words (and definitions) X, Y, Z\n"
    "FW X Y Z ... - function words X Y Z: in word W phone A becomes W.A\n"
    "IR           - raw input mode: words are white space delimited strings\n"
    "               (quotes and backslashes are plain characters)\n"
    "LC [X]       - left-context phones; the first phone a becomes X-a if X given\n"
    "LP           - convert all phones to lowercase\n"
    "LW           - convert all words to lowercase\n"
    "MP X A B ... - merge any sequence of phones A B ... into X\n"
    "RC [X]       - right-context phones; the last phone z becomes z+X if X given\n"
    "RP X A B ... - replace all occurrences of phones A or B ... by X\n"
    "RS system    - remove stress marking: system = cmu\n"
    "RW X A B ... - replace all occurrences of word A or B ... by X\n"
    "SP X A B ... - split phone X into the sequence A B ...\n"
    "TC [X [Y]]   - triphones; the first phone a becomes X-a+b if X given, the\n"
    "               last y-z+Y if Y given (else y-z+X if X given)\n"
    "UP           - convert all phones to uppercase\n"
    "UW           - convert all words to uppercase\n\n";

void set_option(const OptionValue& o, HDManJob& job) {
  const std::string v = o.values.empty() ? "" : o.values[0];
  switch (o.letter) {
    case 'a': job.comment_chars = v; break;
    case 'b': job.merge.boundary = v; break;
    case 'e': job.script_dir = v; break;
    case 'g': job.global_script = v; break;
    case 'i': job.merge.out_syms = true; break;
    case 'j': job.merge.probs = true; break;
    case 'l': job.log_file = v; break;
    case 'm': job.merge.merge = true; break;
    case 'n': job.phone_list_file = v; break;
    case 'o': job.merge.null_output = true; break;
    case 'p': job.defined_phones_file = v; break;
    case 't': job.merge.tag_sources = true; break;
    case 'w': job.word_list_file = v; break;
    default: break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ToolSpec spec;
  spec.name = "HDMan";
  spec.synopsis = "HDMan [options] newDict srcDict1 srcDict2 ...";
  spec.unknown_switch_code = 1419;
  spec.options = {
      {'a', "s", "s", "chars in s start comment lines", "#"},
      {'b', "s", "s", "define word boundary symbol", "#"},
      {'e', "s", "dir", "look for edit scripts in dir", ""},
      {'g', "s", "f", "global dictionary is in file f", "global.ded"},
      {'h', "ii", "i j", "skip 1st i lines of j'th dic file", "0"},
      {'i', "", "", "include output symbols", "off"},
      {'j', "", "", "include pronunciation probabilities", "off"},
      {'l', "s", "s", "write log file in file s", "no logging"},
      {'m', "", "", "merge prons from all sources", "first_only"},
      {'n', "s", "f", "output union of all phones to f", "off"},
      {'o', "", "", "disable dictionary output", "enabled"},
      {'p', "s", "f", "load phone list stored in f", ""},
      {'t', "", "", "tag output words with source", "off"},
      {'w', "s", "f", "load word list stored in f", ""},
      standard_option('Q'),
  };
  spec.usage_notes = kCommands;
  return run_tool(argc, argv, spec, [&spec](Args& a, Reporter& rep) {
    HDManJob job;
    if (!a.has('T')) rep.set_trace(static_cast<int>(a.config().get_int("HDMAN", "TRACE").value_or(0)));
    for (const auto& o : a.options()) {
      if (o.letter == 'Q') {
        rep.print(kCommands);
        return 0;
      }
      if (o.letter == 'h') {
        const long skip = htk_checked_int(o, 0, 1000, 0), dict = htk_checked_int(o, 1, 100, 1);
        job.head_skip[static_cast<int>(dict)] = static_cast<int>(skip);
      }
      set_option(o, job);
    }
    const auto& pos = a.positional();
    if (pos.size() < 2) rep.print(usage_text(spec));
    if (pos.empty()) raise(1419, "HDMan: Output dictionary file name expected");
    if (pos.size() > 101) raise(1430, "HDMan: Number of srcDicts exceeded 100");
    job.out_dict = pos[0];
    job.sources.assign(pos.begin() + 1, pos.end());
    run_hdman(job, rep);
    return 0;
  });
}
