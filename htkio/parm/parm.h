// HTK parameter files (HParm): reading with conversion to the configured
// target kind, and writing as HCopy writes.
//
// File layout: a 12-byte header (nSamples int32, sampPeriod int32 in 100 ns,
// sampSize int16 bytes per frame, parmKind int16), big-endian unless
// NATURALREADORDER / NATURALWRITEORDER; then the frames. _C (compressed)
// files hold float A and B vectors first (counted as 4 samples in nSamples)
// and then int16 values x*A-B; _K files end with a 16-bit checksum of the
// data words. WAVEFORM files hold int16 samples.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "htkio/base/config.h"
#include "htkio/base/report.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

struct FeatureXForm;  // feature_xform.h

using FrameMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Observations {
  ParmKind kind = 0;          // kind of the data as held (after conversion)
  int64_t sample_period = 0;  // 100 ns units
  FrameMatrix data;           // rows = frames
  int frames() const { return static_cast<int>(data.rows()); }
  int dim() const { return static_cast<int>(data.cols()); }
};

// The 12-byte header as stored.
struct ParmHeader {
  int32_t n_samples = 0;
  int32_t sample_period = 0;
  int16_t samp_size = 0;
  ParmKind kind = 0;
};

// A parameter file as stored, decoded to floats but not converted: what
// HList -h reports as the source.
struct ParmSource {
  std::string name;       // logical name (extended names: the part before '=')
  ParmHeader header;      // as in the file
  ParmKind file_kind = 0; // header kind (with _C/_K)
  std::string format = "HTK";  // file format (SOURCEFORMAT), as HList -h shows it
  // A waveform's sample period as HTK holds it (100 ns; fractional for
  // rates such as 22.05 kHz); header.sample_period is it truncated.
  double wave_period = 0.0;
  int dim = 0;            // components per frame (HTK's srcUsed)
  // The frames (after any [s,e] segment), kind = file kind without _C/_K
  // (IREFC becomes LPREFC, as HTK stores it internally). WAVEFORM data is
  // one column of int16 sample values.
  Observations obs;
};

// Byte order and format choices HParm takes from the configuration.
bool natural_read_order(const Config& cfg);
bool natural_write_order(const Config& cfg);

// Reads the header and data of `file` (an extended name is allowed). Checks
// SOURCEKIND, the file size against the header, and the CRC of _K files.
// Errors (HtkError, naming the file): 6310 cannot open, 6313 bad or truncated
// header / size mismatch / bad segment, 6320 kind differs from SOURCEKIND,
// 6350 CRC error, 6270 unsupported SOURCEFORMAT. A waveform SOURCEFORMAT
// (WAV, NIST, ...) is read by read_waveform_source (waveform_source.h).
ParmSource read_parm_source(const std::string& file, const Config& cfg);

// Only the header of `file` (HTK's ReadHTKHeader, as the tools' IsWave
// check uses it). Throws 6310 (cannot open) or 6313 (bad header).
ParmHeader read_parm_header(const std::string& file, const Config& cfg);
// The tools' IsWave check: read_parm_header, with a failure wrapped in the
// tool's own frame ("IsWave: cannot open File" open_code / "cannot read HTK
// Header" header_code; HList 1110/1113, HCopy 1011/1013).
void check_parm_header(const std::string& file, const Config& cfg, int open_code,
                       int header_code);

// The target kind HParm would use for a source of kind src (with _C/_K):
// TARGETKIND from cfg, ANON -> source kind, ANON_X -> base of source with X.
ParmKind target_kind(ParmKind src, const Config& cfg);

// Converts decoded source frames to `target` as HParm does: removes
// qualifiers the target lacks, changes the base kind of the statics where
// HTK can (LPC/LPREFC/LPCEPSTRA, MELSPEC/FBANK -> MFCC; NUMCEPS, CEPLIFTER),
// appends _D/_A/_T regression coefficients
// (DELTAWINDOW, ACCWINDOW, THIRDWINDOW, SIMPLEDIFFS), zero-means the statics
// for _Z, drops the static energy for _N. src.kind must not have _C/_K.
// Throws 6322 when the conversion is not possible; name is used in messages.
// An input transform `xf` (feature_xform.h) is applied where HParm applies
// it: to the statics before the qualifiers, or to the final vectors.
Observations convert_observations(const Observations& src, ParmKind target, const Config& cfg,
                                  const std::string& name, const FeatureXForm* xf = nullptr);
// The same conversion without the _N step: the table HParm holds, whose
// rows still contain the static energy (kind keeps _N). HList splits these
// rows into streams.
Observations convert_table(const Observations& src, ParmKind target, const Config& cfg,
                           const std::string& name, const FeatureXForm* xf = nullptr);
// A table without the column _N suppresses: the observations.
Observations without_null_energy(Observations table);
// Column of a table row that _N suppresses (-1 if none).
int null_energy_column(ParmKind kind, int table_dim);

// The table HParm holds for a source as read, in kind `target`: a waveform
// source coded first (code_waveform, unless the target is WAVEFORM), then
// convert_table. source_observations drops the _N energy as well. HTK's
// coding warnings go to rep when given.
Observations source_table(const ParmSource& src, ParmKind target, const Config& cfg,
                          Reporter* rep = nullptr, const FeatureXForm* xf = nullptr);
Observations source_observations(const ParmSource& src, ParmKind target, const Config& cfg,
                                 Reporter* rep = nullptr, const FeatureXForm* xf = nullptr);

// Reads a parameter file as HParm does for a tool: read_parm_source then
// conversion to target_kind() (waveforms coded on the fly). Also accepts
// SOURCEFORMAT = CSV (see csv_import.h).
Observations read_observations(const std::string& file, const Config& cfg,
                               const FeatureXForm* xf = nullptr);
// The same for a tool that reports a file it cannot read as HTK's tools
// report their buffer failing: the buffer's frames (for a file that cannot
// be opened), then the tool's own (code, "Function: Config parameters
// invalid", e.g. HVite's 3250 "ProcessFile").
// An HtkFatalError (the input transform's checks) is passed on unframed.
Observations read_observations(const std::string& file, const Config& cfg, int code,
                               const char* function, const FeatureXForm* xf = nullptr);

// Writes as HCopy does: SAVECOMPRESSED, SAVEWITHCRC (default T),
// NATURALWRITEORDER; obs is already in the target kind (_N is not written,
// as HTK drops it). Written atomically. Throws 6352 for an empty buffer,
// 6393 for a compressed value out of range, 5010 if the file cannot be made.
void write_observations(const std::string& file, const Observations& obs, const Config& cfg);

// write_observations in two steps: the file's bytes (with its checks:
// 6352, 6393), then writing them atomically (6311 if the file cannot be
// made), so that a threaded tool can encode off its writing thread.
std::string parm_file_bytes(const std::string& file, const Observations& obs, const Config& cfg);
void write_parm_bytes(const std::string& file, const std::string& bytes);

// The exact bytes write_observations writes.
std::string encode_parm_file(const Observations& obs, bool compressed, bool with_crc,
                             bool natural_order);

// HTK's checksum: words of the data (after the header) in file byte order.
uint16_t parm_crc(const unsigned char* data, size_t n_words16, bool big_endian);

}  // namespace ghtk
