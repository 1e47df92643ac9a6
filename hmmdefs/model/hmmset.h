// The in-memory HMM set: global options, the macro table, physical and
// logical HMMs and the structures they are made of (states, streams,
// mixtures, Gaussians, transition matrices).
//
// Sharing (tying) is by pointer: a structure used in several places is one
// object held by several std::shared_ptr, and a structure that is a macro
// carries its macro name, so a writer emits it once as `~x "name" ...` and
// refers to it by name elsewhere, and a trainer that updates "each distinct
// object once" can key on the pointer (or on the dense `index` fields set
// by HmmSet::set_indexes()).
//
// Numbers are stored as HTK stores them (single precision; transition
// matrices as float logs with LZERO for impossible transitions) so that
// writing reproduces HTK's files digit for digit. For inner loops use the
// compiled view in likelihood.h.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "hmmdefs/model/input_xform.h"
#include "htkio/base/log_math.h"

#include "htkio/parm/parmkind.h"  // ParmKind: HTK parameter kind codes

namespace ghtk {

// HTK's 2*pi (HMath.h; the other constants are in htkio/base/log_math.h).
constexpr double TPI = 6.28318530717959;       // 2*pi as HTK writes it

enum class CovKind : uint8_t { Diag, InvDiag, Full, XForm, LLT, Null };  // HTK's order
enum class DurKind : uint8_t { Null, Poisson, Gamma, Rel, Gen };
// Plain: no shared ~m/~s; Shared: some; Tied: <TMix> streams over one pool
// of ~m macros per stream; Discrete: <DProb> streams over VQ symbols.
enum class HSetKind : uint8_t { Plain, Shared, Tied, Discrete };

// Discrete probabilities are stored as HTK stores them: shorts
// DLOGSCALE * log(p), DLOGZERO for p = 0 (HModel.h).
constexpr double DLOGSCALE = -2371.8;
constexpr short DLOGZERO = 32767;

// A parameter vector: mean (~u), variance (~v), stream weights (~w) or
// duration (~d). `macro` is its macro name, "" when it is written inline.
struct ParamVec {
  std::string macro;
  std::vector<float> v;
  int size() const { return static_cast<int>(v.size()); }
};
using VecPtr = std::shared_ptr<ParamVec>;

// Symmetric n x n matrix stored as HTK's lower triangle, packed by rows:
// element (i,j) with j <= i at i*(i+1)/2 + j (0-based). Used for
// <INVCOVAR> (~i) and <LLTCOVAR> (~c).
struct TriMat {
  std::string macro;
  int n = 0;
  std::vector<float> v;
  float& at(int i, int j) { return i >= j ? v[i * (i + 1) / 2 + j] : v[j * (j + 1) / 2 + i]; }
  float at(int i, int j) const { return i >= j ? v[i * (i + 1) / 2 + j] : v[j * (j + 1) / 2 + i]; }
};
using TriMatPtr = std::shared_ptr<TriMat>;

// One Gaussian (HTK MixPDF, macro ~m).
struct MixPdf {
  std::string macro;
  VecPtr mean;
  CovKind ckind = CovKind::Diag;
  VecPtr var;        // Diag: variances; InvDiag: inverse variances
  TriMatPtr inv;     // Full: inverse covariance; LLT: Choleski factor
  float gconst = static_cast<float>(LZERO);  // LZERO = not yet computed
  int index = 0;     // dense 1-based index (HTK mIdx), see set_indexes()
  int size() const { return mean ? mean->size() : 0; }
};
using MixPdfPtr = std::shared_ptr<MixPdf>;

struct MixtureElem {
  float weight = 0.0f;   // mixture weight (probability, not log)
  MixPdfPtr pdf;
};

// The mixture of one stream of one state. In a tied-mixture set `mix`
// holds the stream's weights over its pool (pdf m = the pool's Gaussian m);
// in a discrete set `mix` is empty and `dprob` holds one scaled log
// probability per VQ symbol.
struct StreamElem {
  std::vector<MixtureElem> mix;   // mixture m (1-based in files) at m-1
  std::vector<short> dprob;       // DISCRETEHS: symbol m (1-based) at m-1
  int num_mix() const { return static_cast<int>(mix.size()); }
  // Components as HTK's nMix counts them (<NumMixes>): mixtures or symbols.
  int num_components() const { return dprob.empty() ? num_mix() : static_cast<int>(dprob.size()); }
};

// The Gaussians a tied-mixture stream shares (HTK TMixRec): macros
// ~m "NAME1" .. "NAMEM" named after the <TMix> generic name.
struct TiedPool {
  std::string name;
  std::vector<MixPdfPtr> mixes;   // pool Gaussian m (1-based) at m-1
};

// An emitting state (HTK StateInfo, macro ~s).
struct StateInfo {
  std::string macro;
  std::vector<StreamElem> streams;  // stream s (1-based in files) at s-1
  VecPtr weights;   // stream weights; null for one stream without <SWEIGHTS>
  VecPtr dur;       // state duration parameters, usually null
  int index = 0;    // dense 1-based index (HTK sIdx), see set_indexes()
};
using StatePtr = std::shared_ptr<StateInfo>;

// Transition matrix (macro ~t), n x n including entry and exit states,
// stored as float logs as HTK keeps it in memory: log(p), or LZERO for
// p <= MINLARG; the last row is all LZERO.
struct TransMat {
  std::string macro;
  int n = 0;
  std::vector<float> logp;   // row-major, i*n + j, 0-based
  int index = 0;             // dense 1-based index (HTK tIdx)

  float log_prob(int i, int j) const { return logp[i * n + j]; }
  // exp of the stored log, 0 below LSMALL (HTK's L2F).
  double prob(int i, int j) const;
  // Stores log(p) (LZERO for p <= MINLARG) as HTK does.
  void set_prob(int i, int j, double p);
};
using TransPtr = std::shared_ptr<TransMat>;

// A physical HMM (macro ~h).
struct HmmDef {
  std::string name;          // physical name
  int num_states = 0;        // N, entry and exit included; 0 = not loaded yet
  std::vector<StatePtr> states;  // size N: states[i] for i in 1..N-2 (0-based); ends null
  TransPtr trans;
  VecPtr dur;                // model duration parameters, usually null
  int nuse = 0;              // logical HMMs that map to it
  int index = 0;             // dense 1-based index in HTK's scan order
  int num_emitting() const { return num_states - 2; }
  StateInfo& state(int i) { return *states[i]; }        // 0-based, 1..N-2
  const StateInfo& state(int i) const { return *states[i]; }
};
using HmmPtr = std::shared_ptr<HmmDef>;

// Global options (~o) of a set.
struct HmmOptions {
  int vec_size = 0;
  std::vector<int> swidth;     // stream widths; empty until known
  ParmKind parm_kind = 0;
  CovKind cov_kind = CovKind::Null;
  DurKind dur_kind = DurKind::Null;
  std::string hmm_set_id;      // <HMMSETID>, "" if none
  bool frozen = false;         // HTK optSet: options complete and fixed
  int num_streams() const { return static_cast<int>(swidth.size()); }
};

// One entry of the macro table. Exactly one pointer is set, matching type:
// 'h' 'l' -> hmm; 's' -> state; 'm' -> mix; 'u' 'v' 'w' 'd' -> vec;
// 'i' 'c' -> tri; 't' -> trans. Type '*' marks a deleted entry (HTK keeps
// those in the table; they are skipped everywhere). The structure's own
// `macro` field must hold the entry's name (define_macro sets both): the
// writers use it to emit `~x "name"` references.
struct MacroEntry {
  char type = 0;
  std::string name;
  int fidx = 0;       // MMF the entry belongs to (1-based), 0 = none yet
  uint32_t hash = 0;  // HTK's bucket (MacroHash)
  uint64_t seq = 0;   // insertion number: newer entries come first in a bucket
  HmmPtr hmm;
  StatePtr state;
  MixPdfPtr mix;
  VecPtr vec;
  TriMatPtr tri;
  TransPtr trans;
};

// An MMF named by -H (or added while saving): fidx = position + 1.
struct MmfFile {
  std::string path;
  bool loaded = false;
};

// HTK's macro hash: h = c + 31*h over the (signed) chars, mod 250007.
uint32_t macro_hash(const std::string& name);

class HmmSet {
 public:
  HmmOptions opts;
  HSetKind kind = HSetKind::Plain;
  // TIEDHS: the pool of stream s (1-based) at s-1; empty otherwise.
  std::vector<TiedPool> tied_pools;
  bool allow_tee = false;     // HTK allowTMods: keep entry->exit transitions
  std::vector<MmfFile> mmfs;
  // The MMF (fidx) that macros and models made by editing belong to: 0 (a
  // home is found when saving) unless HHEd's UF names one.
  int edit_fidx = 0;
  // The input transform of the set (<INPUTXFORM> in ~o), or null.
  InputXFormPtr input_xform;
  // The file an inline <INPUTXFORM> was read from: HTK names such a
  // transform after it in its messages.
  std::string input_xform_file;
  // The ~j macros, kept apart from the table because nothing but the
  // options refers to them; in definition order.
  std::vector<InputXFormPtr> input_xform_macros;
  InputXFormPtr find_input_xform(const std::string& name) const;

  // ---- macro table ----
  // Adds an empty entry (the caller sets its pointer and names the
  // structure); HtkError 7036 if (type, name) already exists.
  MacroEntry& add_macro(char type, const std::string& name, int fidx);
  // Adds a macro for the structure held by `body` (one pointer set, as in
  // MacroEntry) and gives the structure the macro's name, so that writers
  // refer to it by name.
  MacroEntry& define_macro(char type, const std::string& name, int fidx, const MacroEntry& body);
  MacroEntry* find_macro(char type, const std::string& name);
  const MacroEntry* find_macro(char type, const std::string& name) const;
  // Gives the entry a new name, keeping its place in the table (HTK
  // assigns the new id in place, as HInit -o does). HtkError 7036 if the
  // new (type, name) exists.
  void rename_macro(MacroEntry& m, const std::string& new_name);
  // Marks the entry deleted (type '*'), as HTK's DeleteMacro.
  void delete_macro(MacroEntry& m);
  // Deleted entries that belonged to no MMF (HTK keeps them in its table,
  // and its FixOrphanMacros counts them as macros to home).
  int num_deleted_orphans() const;
  // All live entries in HTK's table order: bucket 0 up, newest first in a
  // bucket. This is the order HTK writes macros and models in.
  std::vector<MacroEntry*> table_order();
  std::vector<const MacroEntry*> table_order() const;

  // ---- models ----
  // Logical name -> model (nullptr if unknown).
  HmmDef* find_logical(const std::string& name);
  const HmmDef* find_logical(const std::string& name) const;
  HmmDef* find_physical(const std::string& name);
  const HmmDef* find_physical(const std::string& name) const;
  // Creates logical `logical` mapped to physical `physical` (created, not
  // yet loaded, if new). HtkError 7036 on a repeated logical name.
  HmmDef& add_hmm(const std::string& logical, const std::string& physical);
  // Adds logical name `logical` for the (physical) model hmm, its entry in
  // MMF fidx (HHEd's DP). HtkError 7036 on a repeated logical name.
  void add_logical(const std::string& logical, const HmmPtr& hmm, int fidx);
  // HHEd's CL (SwapLists): every model entry ('l', 'h') of this set is
  // deleted and those of `list` (a set made from an HMM list, its models
  // filled in) are added in its table order; the logical order is list's.
  void swap_models(const HmmSet& list);
  // Logical names in the order they were added (HMM-list order).
  const std::vector<std::string>& logical_names() const { return logical_order_; }
  // Physical models in HTK's table order.
  std::vector<HmmDef*> physical_hmms();
  std::vector<const HmmDef*> physical_hmms() const;
  int num_logical() const { return static_cast<int>(logical_order_.size()); }
  int num_physical() const;

  // ---- indexes (HTK SetIndexes) ----
  // Numbers distinct transition matrices, states and Gaussians 1..n in
  // HTK's order (macros first, in table order, then the rest in model scan
  // order) and stores them in the `index` fields.
  void set_indexes();
  int num_trans_indexed() const { return num_trans_; }
  int num_states_indexed() const { return num_states_; }
  int num_mix_indexed() const { return num_mix_; }

  // The variance floor of stream s (1-based) from macro ~v "varFloor<s>",
  // or nullptr.
  const ParamVec* var_floor(int s) const;

 private:
  std::vector<std::unique_ptr<MacroEntry>> table_;   // insertion order
  std::unordered_map<std::string, MacroEntry*> index_;  // type + name
  std::vector<std::string> logical_order_;
  uint64_t next_seq_ = 0;
  std::vector<MacroEntry*> order_;   // table_order() cache
  bool order_valid_ = false;         // cleared by add_macro/delete_macro
  int num_trans_ = 0, num_states_ = 0, num_mix_ = 0;
};

// Names of the enums as HTK writes them ("DIAGC", "NULLD", ...).
const char* cov_kind_name(CovKind k);
const char* dur_kind_name(DurKind k);

// HInit/HCompV -o: the model (and its logical name) takes a new name,
// which also names its output file.
void rename_hmm(HmmSet& hs, HmmDef& hmm, const std::string& name);

}  // namespace ghtk
