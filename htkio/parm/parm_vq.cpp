#include "htkio/parm/parm_vq.h"

#include <cstdint>
#include <vector>

#include "htkio/base/error.h"
#include "htkio/vq/vq_codebook_file.h"

namespace ghtk {

VqCodebook load_target_codebook(const Config& cfg, ParmKind tgt) {
  const auto path = cfg.get_string("HPARM", "VQTABLE");
  if (!path)
    throw HtkError(6350, "ReadChanFiles: No VQ Table Given in Configuration")
        .wrap(6350, "InitParm: ReadChanFiles failed");
  return read_vq_codebook(*path, int(int16_t(tgt & ~HASVQ)));
}

VqCodebook load_tool_codebook(const Config& cfg, int init_code, const std::string& tool) {
  const auto tk = cfg.get_string("HPARM", "TARGETKIND");
  const ParmKind tgt = tk ? kind_from_string(*tk) : ParmKind(ANON);
  if (!has(tgt, HASVQ)) return VqCodebook();
  try {
    return load_target_codebook(cfg, tgt);
  } catch (HtkError& e) {
    if (e.code() == 6350) e.wrap(init_code, tool + ": InitParm failed");
    throw;
  }
}

Observations quantise_table(const Observations& table, const StreamLayout& L,
                            const VqCodebook& cb) {
  const int ns = int(L.widths.size());
  Observations out;
  out.kind = DISCRETE | (table.kind & HASNULLE);
  out.sample_period = table.sample_period;
  out.data.resize(table.frames(), ns);
  std::vector<std::vector<float>> v;
  for (int t = 0; t < table.frames(); ++t) {
    extract_observation(table.data.row(t).data(), L, v);
    for (int s = 0; s < ns; ++s) out.data(t, s) = float(vq_index(cb, s, v[s].data(), L.widths[s]));
  }
  return out;
}

}  // namespace ghtk
