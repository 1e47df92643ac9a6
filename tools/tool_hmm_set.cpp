#include "tools/tool_hmm_set.h"

#include "htkio/base/error.h"

namespace ghtk {

void load_tool_hmm_set(HmmSet& hs, const ToolHmmSource& src, const MmfConfig& cfg, int code,
                       Reporter& rep) {
  try {
    for (const std::string& h : src.mmf_files) add_mmf(hs, h);
    make_hmm_set(hs, src.hmm_list);
  } catch (HtkError& e) {
    throw e.wrap(code, "Initialise: MakeHMMSet failed");
  }
  try {
    load_hmm_set(hs, src.hmm_dir, src.hmm_ext, cfg, &rep);
  } catch (HtkError& e) {
    throw e.wrap(code, "Initialise: LoadHMMSet failed");
  }
}

}  // namespace ghtk
