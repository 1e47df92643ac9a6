// HResults: scores recognised transcriptions against references as HTK
// 3.4.1 does (DP alignment, SENT/WORD figures, per-file and per-speaker
// lines, aligned transcriptions, confusion matrix, NIST layout, word
// spotting figures of merit) and prints its reports to the character.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "transcription/scoring/string_align.h"

namespace ghtk {

struct ScoringOptions {
  std::string phrase_label = "SENT";  // -a, PHRASELABEL
  std::string unit_label = "WORD";    // -b, PHONELABEL
  bool ignore_case = false;           // -c, IGNORECASE
  int max_depth = 1;                  // -d: best of the first N alternatives
  // -e: (class, label) pairs in command-line order; label is read as class.
  std::vector<std::pair<std::string, std::string>> equivalences;
  bool full = false;                  // -f: per-file results
  bool nist_format = false;           // -h (NISTSCORE sets -h and -n)
  std::optional<std::string> speaker_mask;  // -k, SPEAKERMASK
  bool nist_align = false;            // -n
  bool phone_stats = false;           // -p: confusion matrix
  bool aligned = false;               // -t: aligned transcriptions
  bool word_spot = false;             // -w
  double fa_time_unit = 1.0;          // -u: hours per false-alarm unit
  std::string null_name = "???";      // -z
  int max_word_len = 5;               // MAXWORDLEN: confusion matrix header rows
  int ref_level = 0, test_level = 0;  // REFLEVEL, TESTLEVEL
  std::string date;  // the header's date as ctime() writes it; "" = when it is printed
};

// Reads HResults' label list: the first word of each non-blank line.
// Throws HtkError 3310 if the file cannot be read.
// The labels of a label list file: the first word of each line.
std::vector<std::string> parse_label_list(const std::string& text);

// Accumulates the statistics of one HResults run and prints as it goes
// (per-file lines, aligned transcriptions) and at the end, through out.
class ResultsScorer {
 public:
  // Prints the "Sentence Scores" banner for -f (HTK's Initialise). Throws
  // HtkError 3332 when -p is asked with more than 200 labels.
  ResultsScorer(const ScoringOptions& options, const std::vector<std::string>& labels,
                Reporter& out);
  ~ResultsScorer();

  // The header's "Ref" name (last -I MLF, else -L dir) and "Rec" names
  // (the first 5 recognition files, added as they are processed).
  void set_ref_id(const std::string& id) { ref_id_ = id; }
  void add_rec_id(const std::string& id);

  // Scores one file. rec_name/lab_name are the names HTK reports (the MLF
  // pattern or file name of the recognised and the reference labels).
  // Throws HtkError 3331 for a label missing from the list when -p (or -w)
  // needs its index.
  void match(const std::string& rec_name, const std::string& lab_name, const Transcription& rec,
             const Transcription& ref);

  // Prints the final report ("No transcriptions found" when files == 0,
  // and HTK's note when file_limit stopped the run).
  void finish(int files, bool limit_reached);

 private:
  struct Speaker {
    int ins = 0, del = 0, sub = 0, hit = 0, nsyms = 0, nphr = 0, phrcor = 0;
  };
  struct Spot {
    float score;
    bool hit;
  };

  int id_of(const std::string& name);
  const std::string& name_of(int id) const { return names_[id]; }
  int index_of(int id) const;
  std::vector<int> symbols(const LabelList& ll, int level);
  void normalise(LabelList& ll, int level);
  void match_rec(const std::string& rec_name, const std::string& lab_name,
                 const Transcription& rec, const std::vector<int>& ref);
  void match_spot(const std::string& rec_name, const Transcription& rec, const LabelList& ref);
  bool record(const AlignCounts& c, const std::string& rec_name);
  void collect(const Alignment& a, const std::vector<int>& ref, const std::vector<int>& test);

  // Printing (scorer_print.cpp).
  void print_bar(int width, char c, const std::string& title);
  void print_header();
  void print_file(const std::string& name, const AlignCounts& c);
  void print_aligned(const std::string& lab_name, const std::string& rec_name, const Alignment& a,
                     const std::vector<int>& ref, const std::vector<int>& test);
  void print_speakers();
  void print_global();
  void print_confusion();
  // Word spotting figures (word_spot.cpp).
  void print_spot_stats();
  float hit_rate(int idx, int fa_per_hour) const;
  float fom(int idx) const;

  ScoringOptions opt_;
  Reporter& out_;
  std::unordered_map<std::string, int> ids_;
  std::vector<std::string> names_;
  std::vector<int> list_ids_;       // label list, in order (index 1.. = position + 1)
  std::vector<int> list_index_;     // label id -> 1-based list index, 0 if none
  int null_id_;
  std::string ref_id_;
  std::vector<std::string> rec_ids_;
  int htk_width_ = 66;
  bool header_printed_ = false;
  long ins_ = 0, del_ = 0, sub_ = 0, hits_ = 0, nsyms_ = 0, nphr_ = 0, phrcor_ = 0;
  std::map<std::string, Speaker> speakers_;
  int speaker_fails_ = 0;
  // Confusion matrix, indexed [ref][test] by list index - 1.
  std::vector<std::vector<int>> con_;
  std::vector<int> con_del_, con_ins_;
  // Word spotting: per keyword spots (descending score), occurrences,
  // total duration in 100 ns, non-keywords seen, FOM table.
  std::vector<std::vector<Spot>> spots_;
  std::vector<int> key_occs_;
  double total_dur_ = 0.0;
  int non_keys_ = 0;
  int fom_n_ = 0;
  float fom_a_ = 0.0f;
  std::vector<std::vector<float>> fom_tab_;
};

}  // namespace ghtk
