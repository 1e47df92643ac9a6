#include "hmmdefs/adapt/adapt_settings.h"

#include <sstream>

#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

std::vector<int> parse_conf_int_vec(const std::string& s) {
  std::istringstream in(s);
  std::string head;
  if (!(in >> head)) raise(999, "ParseConfIntVec: format is  n b1 ... bn");
  if (head != "IntVec") raise(999, "ParseConfIntVec: format is IntVec d d d ....");
  int n = 0;
  in >> n;
  std::vector<int> v;
  int b = 0;
  while (static_cast<int>(v.size()) < n && in >> b) v.push_back(b);
  std::string rest;
  if (in >> rest || static_cast<int>(v.size()) != n || n < 1)
    raise(999, "ParseConfIntVec: residual elements - format is  n b1 ... bn");
  return v;
}

namespace {

// The per-kind prefix of HTK's older variables (MLLRMEANSPLITTHRESH ...).
const char* kind_prefix(XFormKind k) {
  switch (k) {
    case XFormKind::MllrMean:
      return "MLLRMEAN";
    case XFormKind::MllrCov:
      return "MLLRCOV";
    case XFormKind::Cmllr:
      return "CMLLR";
    default:
      return nullptr;
  }
}

std::optional<std::string> kind_string(const Config& cfg, XFormKind k, const char* name) {
  if (auto v = cfg.get_string("HADAPT", name)) return v;
  const char* p = kind_prefix(k);
  return p ? cfg.get_string("HADAPT", std::string(p) + name) : std::nullopt;
}

}  // namespace

AdaptSettings AdaptSettings::from_config(const Config& cfg) {
  AdaptSettings s;
  cfg.mark_seen("HADAPT");
  s.trace = static_cast<int>(cfg.int_or("HADAPT", "TRACE", 0));
  s.min_occ = static_cast<float>(cfg.float_or("HADAPT", "MINOCCTHRESH", 0.0));
  s.keep_distinct = cfg.bool_or("HADAPT", "KEEPXFORMDISTINCT", true);
  s.save_spkr_models = cfg.bool_or("HADAPT", "SAVESPKRMODELS", false);
  s.use_bias = cfg.bool_or("HADAPT", "USEBIAS", true);
  if (auto k = cfg.get_string("HADAPT", "TRANSKIND")) s.kind = xform_kind_from(*k);
  s.max_iter = static_cast<int>(cfg.int_or("HADAPT", "MAXXFORMITER", 10));
  const float general = static_cast<float>(cfg.float_or("HADAPT", "SPLITTHRESH", -1000.0));
  const char* p = kind_prefix(s.kind);
  s.split_thresh =
      general > 0 ? general
      : p ? static_cast<float>(cfg.float_or("HADAPT", std::string(p) + "SPLITTHRESH", 1000.0))
          : 0.0f;
  const auto general_kind = cfg.get_string("HADAPT", "ADAPTKIND");
  if (general_kind && adapt_kind_from(*general_kind) != AdaptKind::Base)
    s.adapt_kind = AdaptKind::Tree;
  else if (auto k = p ? cfg.get_string("HADAPT", std::string(p) + "ADAPTKIND") : std::nullopt)
    s.adapt_kind = adapt_kind_from(*k);
  s.base_class = kind_string(cfg, s.kind, "BASECLASS");
  s.reg_tree = kind_string(cfg, s.kind, "REGTREE");
  if (auto b = kind_string(cfg, s.kind, "BLOCKSIZE")) s.block_size = parse_conf_int_vec(*b);
  for (const char* v : {"MLLRDIAGCOV", "SWAPXFORMS", "MLLRCOV2CMLLR", "SAVESPKRMODELS"})
    if (cfg.bool_or("HADAPT", v, false)) raise(999, strf("HADAPT: %s is not supported", v));
  if ((s.kind == XFormKind::MllrCov || s.kind == XFormKind::Semit) && s.use_bias)
    raise(999, "Cannot have a Bias with a Full variance transform");
  return s;
}

}  // namespace ghtk
