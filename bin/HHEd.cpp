// HHEd: edit a set of HMMs with a script of commands (HTK 3.4.1
// compatible subset: AT RT MU TI UT CO RN SH; an empty script merges or
// converts a set, e.g. `HHEd -d hmm0/flat -w hmm0/hmmdefs empty.hed list`).
#include <algorithm>
#include <string>

#include "hmmdefs/edit/hmm_edit.h"
#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{"HHEd",
                "HHEd [options] edCmdFile hmmList",
                {{'d', "s", "s", "dir to find hmm definitions", "current"},
                 {'o', "s", "s", "extension for new hmm files", "as src"},
                 {'w', "s", "mmf", "Save all HMMs to macro file mmf s", "as src"},
                 {'x', "s", "s", "extension for hmm files", "none"},
                 {'z', "", "", "zero all aliases", "off"},
                 standard_option('B'), standard_option('H'), standard_option('M'),
                 standard_option('T')},
                2619,
                "\n Commands: AT RT MU TI UT CO RN SH (HTK 3.4.1 semantics).\n"};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    if (a.positional().empty()) raise(2619, "HHEd: Edit script file name expected");
    if (a.positional().size() < 2) raise(2619, "HHEd: HMM list file name expected");
    if (a.positional().size() > 2) raise(2619, "HHEd: Unexpected extra args on command line");
    if (a.has('z')) raise(2619, "HHEd: -z is not supported");
    const MmfConfig mcfg = MmfConfig::from_config(a.config());
    const std::string script = read_file(a.positional()[0], 2610, "DoEdit");
    HmmSet hs;
    hs.allow_tee = true;  // HTK loads these sets with tee models allowed
    for (const OptionValue* h : a.all('H')) add_mmf(hs, h->values[0]);
    make_hmm_set(hs, a.positional()[1]);
    load_hmm_set(hs, a.str_or('d', ""), a.str_or('x', ""), mcfg, &r);
    if (r.trace() != 0) {
      int max_states = 0, max_mixes = 0;
      for (const HmmDef* h : hs.physical_hmms()) {
        max_states = std::max(max_states, h->num_states);
        for (int i = 1; i + 1 < h->num_states; ++i)
          for (const StreamElem& se : h->states[i]->streams)
            max_mixes = std::max(max_mixes, se.num_mix());
      }
      r.printf("HHEd\n %d/%d Models Loaded [%d states max, %d mixes max]\n", hs.num_logical(),
               hs.num_physical(), max_states, max_mixes);
    }
    HHEdEditor ed(hs, r);
    ed.run_script(script, a.positional()[0]);
    if (r.tracing(7)) r.print("\nSaving new HMM files ...\n");
    ed.finish();
    if (a.has('w')) save_in_one_file(hs, a.str('w'));
    save_hmm_set(hs, a.str_or('M', ""), a.str_or('o', ""), "", a.has('B') || mcfg.save_binary, mcfg);
    if (r.tracing(7)) r.print("Edit Complete\n");
    return 0;
  });
}
