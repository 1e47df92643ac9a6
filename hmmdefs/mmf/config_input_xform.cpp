#include "hmmdefs/mmf/config_input_xform.h"

#include "hmmdefs/mmf/mmf_parser.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/labels/label.h"

namespace ghtk {

InputXFormPtr load_config_input_xform(const Config& cfg) {
  const auto fn = cfg.get_string("HPARM", "MATTRANFN");
  if (!fn) return nullptr;
  const std::string name = base_name(*fn);
  std::string text;
  try {
    text = read_file(*fn, 5010, "InitSource");
  } catch (HtkError&) {
    raise_fatal(7035, "Failed to find macroname " + name);
  }
  HmmSet none;
  MmfSource src(*fn, std::move(text), false);
  return MmfParser(none, src, nullptr).load_standalone_xform(name);
}

namespace {
// The file a set's transform was read from, as HTK names it.
std::string file_of(const HmmSet& hs, const InputXForm& x) {
  if (x.macro.empty()) return hs.input_xform_file;
  if (x.fidx >= 1 && x.fidx <= static_cast<int>(hs.mmfs.size())) return hs.mmfs[x.fidx - 1].path;
  return x.macro;
}
}  // namespace

void set_parm_hmm_set(HmmSet& hs, const InputXFormPtr& cfg_xf, const std::string& cfg_file,
                      std::string* assumed) {
  if (hs.input_xform) {
    const InputXForm& own = *hs.input_xform;
    const std::string own_name = own.macro.empty() ? hs.input_xform_file : own.macro;
    if (own_name != cfg_xf->macro)
      raise_fatal(6396, "Incompatible XForm macros in MMF and config file " + own_name + " and " +
                            cfg_xf->macro);
    *assumed = "Assumed compatible XForm macro " + own_name + " in files " + file_of(hs, own) +
               " and " + cfg_file;
    return;
  }
  std::string speaker;
  if (!hs.opts.hmm_set_id.empty() && !mask_match(cfg_xf->mmf_id_mask, hs.opts.hmm_set_id, &speaker))
    raise_fatal(6396, "HMM Set " + hs.opts.hmm_set_id + " is not compatible with InputXForm");
  cfg_xf->fidx = InputXForm::kLoadedFidx;
  ++cfg_xf->nuse;
  hs.input_xform_macros.push_back(cfg_xf);
  hs.input_xform = cfg_xf;
}

}  // namespace ghtk
