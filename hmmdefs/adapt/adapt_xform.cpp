#include "hmmdefs/adapt/adapt_xform.h"

#include "htkio/base/error.h"

namespace ghtk {

namespace {
constexpr const char* kXFormKinds[] = {"MLLRMEAN", "MLLRCOV", "MLLRVAR", "CMLLR", "SEMIT"};
constexpr const char* kAdaptKinds[] = {"TREE", "BASE"};
}  // namespace

const char* xform_kind_name(XFormKind k) { return kXFormKinds[static_cast<int>(k)]; }
const char* adapt_kind_name(AdaptKind k) { return kAdaptKinds[static_cast<int>(k)]; }

XFormKind xform_kind_from(const std::string& s) {
  for (int i = 0; i < 5; ++i)
    if (s == kXFormKinds[i]) return static_cast<XFormKind>(i);
  raise(999, "Unknown XForm Class kind");
}

AdaptKind adapt_kind_from(const std::string& s) {
  if (s == "TREE") return AdaptKind::Tree;
  if (s == "BASE") return AdaptKind::Base;
  raise(999, "Unknown Adapt kind");
}

}  // namespace ghtk
