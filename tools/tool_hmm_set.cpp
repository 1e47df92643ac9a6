#include "tools/tool_hmm_set.h"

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
  check_input_xform(hs, src.reads_observations);
}

void check_input_xform(const HmmSet& hs, bool reads_observations) {
  if (!hs.input_xform) return;
  const InputXForm& xf = *hs.input_xform;
  if (xf.xform.blocks.size() != 1) raise_fatal(999, "Only full linear transforms currently supported");
  std::string speaker;
  if (!hs.opts.hmm_set_id.empty() && !mask_match(xf.mmf_id_mask, hs.opts.hmm_set_id, &speaker))
    raise_fatal(6396, "HMM Set " + hs.opts.hmm_set_id + " is not compatible with InputXForm");
  if (reads_observations)
    raise(999, "SetParmHMMSet: input transforms (<INPUTXFORM>) are not applied to observations by GraspHTK");
}

void save_tool_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                       bool binary, const MmfConfig& cfg, int code, const char* frame) {
  with_frame(code, frame, [&] { save_hmm_set(hs, hmm_dir, hmm_ext, "", binary, cfg); });
}

}  // namespace ghtk
