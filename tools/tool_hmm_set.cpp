#include "tools/tool_hmm_set.h"

#include "htkio/base/error.h"

namespace ghtk {

void load_tool_hmm_set(HmmSet& hs, const ToolHmmSource& src, const MmfConfig& cfg, int code,
                       Reporter& rep) {
  with_frame(code, "Initialise: MakeHMMSet failed", [&] {
    for (const std::string& h : src.mmf_files) add_mmf(hs, h);
    make_hmm_set(hs, src.hmm_list);
  });
  with_frame(code, "Initialise: LoadHMMSet failed",
             [&] { load_hmm_set(hs, src.hmm_dir, src.hmm_ext, cfg, &rep); });
}

void save_tool_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                       bool binary, const MmfConfig& cfg, int code, const char* frame) {
  with_frame(code, frame, [&] { save_hmm_set(hs, hmm_dir, hmm_ext, "", binary, cfg); });
}

}  // namespace ghtk
