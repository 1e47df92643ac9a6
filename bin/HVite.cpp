// HVite: Viterbi recognition with a word network, or forced alignment.
#include <cstdio>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tools/hvite.h"
#include "tools/hvite_options.h"
#include "tools/hvite_stream.h"

using namespace ghtk;

int main(int argc, char** argv) {
  return run_tool(argc, argv, hvite_tool_spec(), [](Args& a, Reporter& rep) {
    if (a.has('F')) a.config().set("HPARM", "SOURCEFORMAT", a.str('F'));  // HTK's -F
    HViteOptions opt = hvite_options_from(a);
    if (opt.n_toks > 1 && opt.lat_ext.empty() && opt.n_trans == 1)
      rep.warning(3230, "HVite: Performing nbest recognition with no nbest output");
    if (opt.n_toks > 1 && !opt.lat_ext.empty() && opt.n_trans > 1)
      rep.warning(3230, "HVite: Performing nbest recognition with 1-best and lattices output");
    if (opt.n_toks <= 1 && !opt.lat_ext.empty())
      rep.warning(3230, "HVite: lattices (-z) need several tokens (-n i, i > 1); none written");
    HVite hv(opt, a.config(), rep);
    if (a.has('R')) {
      if (!hv.network()) raise(3230, "HVite: streaming (-R) needs a network (-w file)");
      if (opt.n_toks > 1) raise(3230, "HVite: streaming (-R) gives the 1-best only, not with -n");
      std::FILE* in = stdin;
      const auto& pos = a.positional();
      if (pos.size() > 2 && pos[2] != "-") {
        in = std::fopen(pos[2].c_str(), "rb");
        if (!in) raise(3210, "HVite: cannot open stream " + pos[2]);
      }
      FrameReader reader(in, stream_format_from_string(a.str('R')), hv.models().vec_size(),
                         a.config().int_or("", "TARGETRATE", 100000),
                         a.config().bool_or("", "NATURALREADORDER", false));
      run_stream(*hv.network(), hv.models(), opt.dec, reader, stdout);
      if (in != stdin) std::fclose(in);
      return 0;
    }
    hv.run(hvite_data_files(a));
    return 0;
  });
}
