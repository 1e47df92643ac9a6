#include "tools/tool_hmm_set.h"

#include <cstdio>

#include "hmmdefs/mmf/config_input_xform.h"
#include "hmmdefs/model/input_xform_apply.h"
#include "htkio/base/error.h"
#include "htkio/labels/label.h"

namespace ghtk {

void load_tool_hmm_set(HmmSet& hs, const ToolHmmSource& src, const MmfConfig& cfg, int code,
                       Reporter& rep) {
  with_frame(code, "Initialise: MakeHMMSet failed", [&] {
    for (const std::string& h : src.mmf_files) add_mmf(hs, h);
    make_hmm_set(hs, src.hmm_list);
  });
  with_frame(code, "Initialise: LoadHMMSet failed",
             [&] { load_hmm_set(hs, src.hmm_dir, src.hmm_ext, cfg, &rep); });
  check_input_xform(hs);
  if (src.config) adopt_config_xform(hs, *src.config);
}

void adopt_config_xform(HmmSet& hs, const Config& cfg) {
  InputXFormPtr x = load_config_input_xform(cfg);
  if (!x) return;
  std::string assumed;
  set_parm_hmm_set(hs, x, *cfg.get_string("HPARM", "MATTRANFN"), &assumed);
  // HTK's HRError: printed, and the run goes on.
  if (!assumed.empty()) std::fprintf(stderr, "  ERROR [+6396]  %s\n", assumed.c_str());
}

std::optional<FeatureXForm> observation_xform(const Config& cfg) {
  InputXFormPtr x = load_config_input_xform(cfg);
  if (!x) return std::nullopt;
  return feature_xform(*x);
}

void check_input_xform(const HmmSet& hs) {
  if (!hs.input_xform) return;
  const InputXForm& xf = *hs.input_xform;
  feature_xform(xf);  // the check of its blocks
  std::string speaker;
  if (!hs.opts.hmm_set_id.empty() && !mask_match(xf.mmf_id_mask, hs.opts.hmm_set_id, &speaker))
    raise_fatal(6396, "HMM Set " + hs.opts.hmm_set_id + " is not compatible with InputXForm");
}

std::optional<FeatureXForm> observation_xform(const HmmSet& hs) {
  if (!hs.input_xform) return std::nullopt;
  return feature_xform(*hs.input_xform);
}

void save_tool_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                       bool binary, const MmfConfig& cfg, int code, const char* frame) {
  with_frame(code, frame, [&] { save_hmm_set(hs, hmm_dir, hmm_ext, "", binary, cfg); });
}

}  // namespace ghtk
