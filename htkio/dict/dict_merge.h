// HDMan's merge: source dictionaries (each sorted, each with its own edit
// script) read in step, word by word in sort order (or the words of a word
// list), each word taken from the first source that has it (or from all,
// -m), edited by the global script and written out, with HDMan's counts,
// log lines and phone lists. Everything in memory: the caller reads the
// files and writes the outputs.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/dict/dict_script.h"
#include "htkio/dict/dict_source.h"
#include "htkio/dict/phone_tally.h"

namespace ghtk {

struct DictMergeOptions {
  bool merge = false;        // -m: pronunciations from every source
  bool null_output = false;  // -o: no dictionary
  bool out_syms = false;     // -i
  bool probs = false;        // -j
  bool tag_sources = false;  // -t
  bool logging = false;      // -l
  bool phone_list = false;   // -n
  std::string boundary = "#";  // -b
  std::optional<std::vector<std::string>> word_list;  // -w (sorted here when it is not)
  std::vector<std::string> defined_phones;            // -p
};

// HDMan's per-dictionary counts (the log's usage table).
struct DictUsage {
  std::string path;
  int total_words = 0, words_used = 0, total_prons = 0, prons_used = 0;
};

class DictMerger {
 public:
  DictMerger(const DictMergeOptions& opt, std::string out_path, DictScript global);
  void add_source(std::unique_ptr<DictSource> src, DictScript script);
  // Merges everything; traces go to rep.
  void run(Reporter& rep);

  const std::string& dictionary() const { return dict_; }
  const std::string& phone_list() const { return tally_.phone_list(); }
  // The log's lines written while merging (missing words, boundary
  // warnings), then the statistics HDMan ends its log with.
  const std::string& log_lines() const { return log_; }
  std::string log_summary() const;

 private:
  struct Input {
    std::unique_ptr<DictSource> src;
    DictScript script;
    DictUsage use;
  };
  bool fill_inputs(std::vector<bool>& valid);
  const std::string& lowest_next_word() const;
  int active_inputs() const;
  void edit(DictWord& w, const DictScript& s, bool is_input, const std::string& name,
            DictUsage& use, Reporter& rep);
  void copy_word(Input& in, Reporter& rep);
  void append_word(Input& in, Reporter& rep);
  void remove_duplicates(Reporter& rep);
  void write_word();
  void note_missing(Reporter& rep);
  void trace_valid(const std::vector<bool>& valid, Reporter& rep) const;
  void merge_word(const std::vector<bool>& valid, size_t i, Reporter& rep);
  std::string entry_text(const DictWord& w, const DictPron& p, int margin) const;
  std::string word_text(const DictWord& w, int margin) const;

  DictMergeOptions opt_;
  DictScript global_;
  std::vector<Input> inputs_;
  DictWord out_;  // HDMan's output buffer: kept from word to word
  DictUsage out_use_;
  PhoneTally tally_;
  std::vector<std::string> words_;
  size_t next_listed_ = 0;
  std::string required_;
  int num_out_ = 0, num_missing_ = 0;
  std::string dict_, log_;
};

// The first word of every line (HDMan's word and phone lists).
std::vector<std::string> read_word_column(const std::string& text, const std::string& origin);

}  // namespace ghtk
