// HTK's HADAPT configuration variables (HAdapt's InitAdapt): the kind of
// transform HERest -u a estimates, its classes, blocks, bias and
// thresholds. The general variables (TRANSKIND, SPLITTHRESH, BLOCKSIZE,
// BASECLASS, REGTREE, ADAPTKIND) win over the per-kind ones (MLLRMEAN...,
// CMLLR..., MLLRCOV...), as in HTK.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "hmmdefs/adapt/adapt_xform.h"

namespace ghtk {

class Config;

struct AdaptSettings {
  int trace = 0;                         // HADAPT: TRACE
  float min_occ = 0.0f;                  // MINOCCTHRESH
  bool keep_distinct = true;             // KEEPXFORMDISTINCT
  bool save_spkr_models = false;         // SAVESPKRMODELS
  bool use_bias = true;                  // USEBIAS
  XFormKind kind = XFormKind::MllrMean;  // TRANSKIND
  int max_iter = 10;                     // MAXXFORMITER (CMLLR row iterations)
  float split_thresh = 1000.0f;          // the kind's SPLITTHRESH
  AdaptKind adapt_kind = AdaptKind::Base;
  std::optional<std::string> base_class, reg_tree;  // BASECLASS, REGTREE (macro or path)
  std::vector<int> block_size;                      // BLOCKSIZE "IntVec n b1..bn"; empty: one block
  // HtkError 999 as HTK for unknown kinds, a bad IntVec and the option
  // combinations HTK refuses (a bias with MLLRCOV); 999 also for what is
  // not implemented (MLLRDIAGCOV, SWAPXFORMS, MLLRCOV2CMLLR, SAVESPKRMODELS).
  static AdaptSettings from_config(const Config& cfg);
};

// HTK's ParseConfIntVec: "IntVec n b1 ... bn".
std::vector<int> parse_conf_int_vec(const std::string& s);

// HADAPT: TRACE bits HTK's HERest -u a prints with.
constexpr int kTraceTree = 010;     // T_TRE: the regression tree's nodes
constexpr int kTraceXForm = 020;    // T_XFM: "Estimated XForm ..."
constexpr int kTraceSpeaker = 040;  // T_SXF: "Generating transform ..."

}  // namespace ghtk
