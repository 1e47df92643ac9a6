// HTK's adaptation structures (HModel.h, HAdapt): base classes (~b), the
// regression class tree (~r) and adaptation transforms (~a), as HERest -u a
// makes them and HVite -k applies them.
//
// A base class set groups the Gaussians of a model set; a transform holds
// one LinXForm per class that has enough data (the <XFORMWGTSET> maps each
// class to its transform, 0 = none). Numbers are stored as HTK stores them
// (single precision) so that writing reproduces HTK's files digit for digit.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/lin_xform.h"

namespace ghtk {

// HTK's XFormKind, in HTK's order (the names are written as they are).
enum class XFormKind { MllrMean, MllrCov, MllrVar, Cmllr, Semit };
// HTK's AdaptKind.
enum class AdaptKind { Tree, Base };

const char* xform_kind_name(XFormKind k);  // "MLLRMEAN", ...
const char* adapt_kind_name(AdaptKind k);  // "TREE", "BASE"
// HTK's Str2XFormKind / Str2AdaptKind; HtkError 999 for another name.
XFormKind xform_kind_from(const std::string& s);
AdaptKind adapt_kind_from(const std::string& s);

// One Gaussian of a base class, with the model, state, stream and
// component it was named by (HTK writes them so).
struct ClassComponent {
  const HmmDef* hmm = nullptr;
  int state = 0, stream = 0, mix = 0;  // 1-based as in files
  MixPdf* pdf = nullptr;
};

// HTK's BaseClass (MIXBASE): classes 1..n at positions 0..n-1, each in
// HTK's order (the reverse of the item list, repeats dropped).
struct BaseClass {
  std::string macro;        // ~b name
  std::string mmf_id_mask;  // <MMFIDMASK>
  std::string kind = "MIXBASE";
  std::vector<int> swidth;  // <STREAMINFO>, empty when not given
  std::vector<std::vector<ClassComponent>> classes;
  int num_classes() const { return static_cast<int>(classes.size()); }
};
using BaseClassPtr = std::shared_ptr<BaseClass>;

// A node of a regression class tree: children (positions in RegTree::nodes)
// or, for a terminal node, its base classes (1-based numbers).
struct RegTreeNode {
  int index = 0;
  std::vector<int> children;
  std::vector<int> base_classes;
};

// HTK's RegTree: nodes[0] is the root (node 1).
struct RegTree {
  std::string macro;  // ~r name
  BaseClassPtr bclass;
  std::vector<RegTreeNode> nodes;
};
using RegTreePtr = std::shared_ptr<RegTree>;

struct AdaptXForm;
using AdaptXFormPtr = std::shared_ptr<AdaptXForm>;

// HTK's AdaptXForm with its XFormSet and hard class assignment.
struct AdaptXForm {
  std::string macro;  // ~a name
  AdaptKind akind = AdaptKind::Base;
  BaseClassPtr bclass;
  AdaptXFormPtr parent;  // <PARENTXFORM>, or null
  XFormKind xkind = XFormKind::MllrMean;
  std::vector<LinXForm> xforms;  // <LINXFORM> i at i-1
  std::vector<int> assign;       // class b (at b-1) -> transform number, 0 = none
};

}  // namespace ghtk
