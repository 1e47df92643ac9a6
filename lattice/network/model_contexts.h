// The phonetic contexts an HMM list defines, as HTK's HNet works them out
// (HMMSetCxtInfo, DefineContexts): every name left of a '-' or right of a
// '+' in a logical model name is a context; a base phone with no context
// variants in the list is context independent (CI); a model that is not a
// context is context free (CF: skipped, or a word boundary, when contexts
// are looked for, e.g. sil/sp). FindModel turns a phone and its left and
// right context into the logical model name (l-p+r, p+r, l-p or p, as the
// HNET settings allow) and that into the physical model.
#pragma once
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "htkio/dict/dict.h"
#include "lattice/network/network.h"

namespace ghtk {

class ModelContexts {
 public:
  struct Model {
    int hmm = -1;  // physical model index, -1: none
    bool tee = false;
  };

  // Context free: every unit is its own model (HTK's context-independent
  // HMMSetCxtInfo, no contexts defined).
  ModelContexts(const ModelLookup& lookup, const NetworkOptions& opt);
  // Contexts from the logical names of the list. label_order lists names
  // in the order HTK first saw them (HMM list, then dictionary), which is
  // the order of HTK's context numbers. HtkError 8230 for a model that is
  // neither a context nor context independent.
  ModelContexts(const ModelLookup& lookup, const NetworkOptions& opt,
                const std::vector<std::string>& logical, const std::vector<std::string>& label_order);

  int num_contexts() const { return static_cast<int>(names_.size()) - 1; }  // HTK's nc
  // Cross-word expansion: HTK's xc (contexts + 1), 0 for word internal.
  int cross() const { return xc_; }
  void set_cross(int xc) { xc_ = xc; }
  bool has_left() const { return has_left_; }
  bool has_right() const { return has_right_; }
  // HTK's GetHCIContext: the context number of a phone (its base name), 0
  // for none / a word boundary, -1 for a context-free phone to skip.
  int context(const std::string& phone) const;
  bool independent(const std::string& phone) const;  // IsHCIContextInd
  const std::string& name(int c) const;              // ContextName, HtkError 8290
  // HTK's FindModel: hmm -1 if no model fits.
  Model find(int lc, const std::string& phone, int rc) const;
  // HTK's GetHCIModel: HtkError 8231 "Cannot find hmm [l-]p[+r]".
  Model get(int lc, const std::string& phone, int rc) const;
  // FindLContext / FindRContext: the context left (right) of units[pos]
  // within the word, `edge` if none.
  int left_of(const std::vector<std::string>& units, int pos, int edge) const;
  int right_of(const std::vector<std::string>& units, int pos, int edge) const;
  // Whether every unit of every pronunciation is a logical model
  // (ClosedDict) / has a model from word-internal contexts (InternalDict).
  bool closed(const Dictionary& dict) const;
  bool internal(const Dictionary& dict) const;

 private:
  Model lookup(const std::string& logical) const;
  void define(const std::vector<std::string>& logical, const std::vector<std::string>& label_order);

  ModelLookup lookup_;
  NetworkOptions opt_;
  int xc_ = 0;
  bool has_left_ = false, has_right_ = false;
  std::vector<std::string> names_{"<undef>"};  // context c is names_[c]
  std::unordered_map<std::string, int> number_;
  std::unordered_set<std::string> independent_, free_;
};

// The base phone of a logical name (HTK's TriStrip: drops "l-" and "+r").
std::string base_phone(const std::string& logical);

}  // namespace ghtk
