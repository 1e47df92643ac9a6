// HTK transcriptions: label files and master label files (MLFs), read and
// written as HTK 3.4.1's HLabel does.
//
// A label file holds one or more alternatives separated by "///" lines;
// each line is "[start [end]] name [score] {aux_name [aux_score]}", times
// in 100 ns units. HTK stores scores in single precision, so formatting
// prints a score as the float HTK would have kept.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"

namespace ghtk {

struct Label {
  int64_t start = -1, end = -1;  // 100 ns units; -1 = not given
  std::string name;
  std::optional<double> score;
  // Auxiliary levels (HTK "levels"), in order. An empty name means "no
  // label at this level on this line" (HTK's NULL aux label): the word
  // level of a state-level alignment is given only on a word's first state.
  std::vector<std::string> aux_names;
  std::vector<std::optional<double>> aux_scores;  // same length as aux_names
};

struct LabelList {
  std::vector<Label> labels;
  // Number of aux levels of the list (the longest aux_names of its labels).
  size_t max_aux() const;
};

// "///" separates alternatives. An empty label file gives no alternatives
// (HTK's numLists = 0); first() is HTK's GetLabelList(t, 1).
struct Transcription {
  std::vector<LabelList> alternatives;
  // Throws HtkError 6570 when there is no alternative.
  const LabelList& first() const;
};

enum class LabelFormat { HTK, TIMIT, ESPS };
// "HTK", "TIMIT", "ESPS" (HTK's -G / SOURCELABEL names). Throws HtkError
// 6572 for any other name.
LabelFormat label_format_from_string(const std::string& name);

// HLABEL configuration that changes reading and writing.
struct LabelOptions {
  LabelFormat source_format = LabelFormat::HTK;  // SOURCELABEL (or -G)
  LabelFormat target_format = LabelFormat::HTK;  // TARGETLABEL
  int trans_alt = 0;        // TRANSALT: keep only this alternative (1-based), 0 = all
  int trans_lev = 0;        // TRANSLEV: keep only this level (1 = primary), 0 = all
  bool strip_triphones = false;  // STRIPTRIPHONES: "a-b+c" read as "b"
  char label_quote = 0;     // LABELSQUOTE: quote for written names (0 = HTK's rule)
  double time_scale = 1.0;  // HTKLABELTIMESCALE: HTK-format times are multiplied on reading
  // Reads the HLABEL entries of a configuration.
  static LabelOptions from_config(const Config& config);
};

// Parses one label file's text. origin names it in errors; first_line is
// the line number of the text's first line in that file (for MLF entries).
// dot_ends: a line holding only "." ends the text, as in an MLF (HTK also
// applies this to label files once any MLF is loaded). Throws HtkError
// 6550 (HTK), 6552 (TIMIT), 6553 (ESPS), 6570 with "line N of origin".
Transcription parse_label_text(const std::string& text, const std::string& origin,
                               const LabelOptions& options = {}, int first_line = 1,
                               bool dot_ends = false);
Transcription parse_label_text(const std::string& text, const std::string& origin,
                               LabelFormat format);

// Formats as HTK writes a label file / MLF entry body (without the "."):
// times with %.0f (omitted when negative), the score column of a list only
// when some label in it has a non-zero score (then 0.000000 for the others),
// aux names and, per level, aux scores the same way. Tools that implement
// output options (HVite -o S/T/N...) change the Transcription first, as
// HTK does. ESPS target format writes "#" and "end 121 name" lines.
std::string format_label_text(const Transcription& t, const LabelOptions& options = {});

// Writes one label file atomically (HTK's LSave without an MLF).
void write_label_file(const std::string& path, const Transcription& t,
                      const LabelOptions& options = {});

// HTK's DoMatch: '*' any run of characters, '?' any one character.
bool pattern_match(const std::string& s, const std::string& pattern);
// HTK's MaskMatch: as pattern_match, and the characters matched by '%' are
// collected into *speaker. Returns false when s does not match.
bool mask_match(const std::string& mask, const std::string& s, std::string* speaker);

// Finds the transcription of a data file as HTK's HLabel does: loaded MLFs
// (-I, repeatable; patterns with * and ?, "->" and "=>" directory
// searches, "." terminators), else a label file named after the data file
// in the -L dir (or beside the data file) with extension -X (default "lab").
class LabelStore {
 public:
  LabelStore();
  ~LabelStore();
  LabelStore(const LabelStore&) = delete;
  LabelStore& operator=(const LabelStore&) = delete;

  // Loads an MLF's pattern table. Throws HtkError 6510 (cannot open),
  // 6513 (empty), 6551 (no header, missing subdir, junk outside an entry:
  // with file and line).
  void add_mlf(const std::string& path);
  void set_label_dir(const std::string& dir);  // -L
  void set_label_ext(const std::string& ext);  // -X
  void set_format(const std::string& fmt);     // -G HTK/TIMIT/ESPS
  void set_options(const LabelOptions& options) { options_ = options; }
  const LabelOptions& options() const { return options_; }
  size_t num_mlfs() const;

  // The label file name HTK makes for a data file (MakeFN): -L dir or the
  // data file's dir, its base name, extension -X.
  std::string label_name_for(const std::string& data_file) const;
  // data_file like "corpus/data/u1_train_001.usr" -> transcription of
  // "corpus/data/u1_train_001.lab" (found in an MLF as "*/u1_train_001.lab").
  Transcription load_for(const std::string& data_file) const;
  // Looks up an already-made label file name (HTK's LOpen). Throws HtkError
  // 6510 if neither an MLF entry nor a file is found.
  Transcription load(const std::string& label_name) const;
  // The same, reading label files in the given format (HResults' -g/-G).
  Transcription load(const std::string& label_name, LabelFormat format) const;
  bool has(const std::string& data_file) const;
  bool has_label(const std::string& label_name) const;

  // The patterns of the immediate entries of one loaded MLF (0 = first
  // loaded), in file order, as HTK keeps them: "*/name" patterns without
  // their "*/" (HResults iterates over a recognition MLF this way).
  std::vector<std::string> entry_patterns(size_t mlf_index) const;
  // The same entries' names exactly as written in the MLF.
  std::vector<std::string> entry_names(size_t mlf_index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  LabelOptions options_;
};

// True if the file's first line is "#!MLF!#" (HTK's IsMLFFile).
bool is_mlf_file(const std::string& path);

// Writes an output MLF as HVite does: "#!MLF!#", then for each entry a
// quoted name line ("corpus/data/u1_test_001.rec"), the labels, and ".".
// Entries go straight to a temporary file (memory does not grow with the
// MLF); nothing appears at path until commit(). A file that cannot be
// created is reported by commit(), where HTK's tools report it.
class MlfWriter {
 public:
  explicit MlfWriter(const std::string& path, const LabelOptions& options = {});
  ~MlfWriter();
  void add(const std::string& entry_name, const Transcription& t);
  void commit();

 private:
  LabelOptions options_;
  std::unique_ptr<AtomicFile> file_;
  std::optional<HtkError> open_error_;
  bool committed_ = false;
};

}  // namespace ghtk
