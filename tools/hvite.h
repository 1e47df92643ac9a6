// HVite as a library: recognition of data files with a word network, or
// forced alignment with their transcriptions, writing HTK label files or an
// MLF and the per-file summaries HTK prints with -T 1. Files can be decoded
// on several threads; output is emitted in file order, identical to a
// single-threaded run.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/base/report.h"
#include "htkio/dict/dict.h"
#include "htkio/labels/label.h"
#include "htkio/parm/parm.h"
#include "lattice/decoder/decoder.h"
#include "lattice/decoder/lattice_file.h"
#include "lattice/network/network.h"

namespace ghtk {

struct HViteOptions {
  DecoderOptions dec;
  bool align = false;             // -a: networks from transcriptions
  std::string boundary;           // -b: word added at both ends in alignment
  std::string net_file;           // -w s
  bool net_per_file = false;      // -w without a file: SLF per data file
  std::string out_mlf;            // -i
  std::string lab_dir;            // -l
  std::string lab_ext = "rec";    // -y
  std::string lab_form;           // -o
  bool has_lab_form = false;
  std::string lab_in_dir;         // -L
  std::string lab_in_ext = "lab"; // -X
  std::string lab_in_format;      // -G
  std::string lab_out_format;     // -P
  std::vector<std::string> mlfs;  // -I
  std::vector<std::string> mmfs;  // -H
  std::string hmm_dir, hmm_ext;   // -d, -x
  std::string dict_file, hmm_list;
  int threads = 1;                // -N or NUMTHREADS
  double beam_inc = 0.0, beam_lim = 1.0e10;  // -t f inc lim (alignment retries)
  bool force_out = false;         // HREC: FORCEOUT
  // -n i [N]: tokens per state and the number of transcriptions to write.
  int n_toks = 0, n_trans = 1;
  std::string lat_ext;            // -z: lattice files (written with -n i > 1, as HTK)
  LatticeFields lat_fields;       // -q
  // -k: each speaker's adaptation transform SPEAKER[.ext] (the speaker from
  // the -h mask) found in the -J directories, applied while decoding.
  bool use_xform = false;
  std::vector<std::string> xform_dirs;  // -J dir [ext]
  std::string xform_ext;
  std::string speaker_mask = "*.%%%";   // -h (the input mask)
};

// What decoding one file produced: the summary text HTK prints for it and
// the labels to write (none when no token survived).
struct FileOutcome {
  std::string log;
  bool has_labels = false;
  std::string label_name;  // MakeFN(data file, -l dir, -y ext)
  Transcription labels;
  bool has_lattice = false;
  std::string lattice_name, lattice_text;  // -z
  std::vector<std::pair<int, std::string>> warnings;  // (code, text), printed on stderr
  long frames = 0;                                    // observations decoded
};

class HVite {
 public:
  // Loads the models, the dictionary and (for -w FILE) the network;
  // prints HTK's -T 1 start-up lines through rep.
  HVite(const HViteOptions& opt, const Config& cfg, Reporter& rep);
  ~HVite();

  // Decodes (or aligns) every file and writes the labels. Throws HtkError.
  void run(const std::vector<std::string>& files);

  const DecoderModels& models() const;
  const Network* network() const;
  const Dictionary& dictionary() const;
  const HViteOptions& options() const { return opt_; }
  // The input transform applied to the files read (null: none).
  const FeatureXForm* input_xform() const;

 private:
  // What one worker thread keeps from file to file.
  struct Workspace {
    double beam = 0;
    std::unique_ptr<Decoder> decoder;  // of the recognition network, at `beam`
  };
  void process_into(const std::string& file, Workspace& ws, FileOutcome& out) const;
  // One run of files decoded with the current models.
  struct Outputs;
  void run_files(const std::vector<std::string>& files, Outputs& outs);
  // -k: the models adapted to the speaker of file.
  void adapt_to(const std::string& file);
  Observations read_data(const std::string& file) const;
  Decoder& recognition_decoder(Workspace& ws, double beam) const;
  // One decoding pass of obs with dec (made at global beam `beam`); false
  // when no token survived.
  bool decode(const std::string& file, const Observations& obs, Decoder& dec, double beam,
              bool restartable, FileOutcome& out) const;
  std::string summary(const DecodeResult& res) const;
  void set_outputs(const std::string& file, const DecodeResult& res, int64_t period,
                   FileOutcome& out) const;
  std::string make_label_name(const std::string& file) const;
  const ModelCatalog& catalog() const;

  HViteOptions opt_;
  const Config& cfg_;
  Reporter& rep_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// MakeFN as HVite uses it: file's base name with extension ext, in dir
// (or beside the file when dir is empty).
std::string make_output_name(const std::string& file, const std::string& dir,
                             const std::string& ext);

}  // namespace ghtk
