// HHEd: edit a set of HMMs with a script of commands (HTK 3.4.1
// compatible subset: AT RT MU TI UT CO RN SH; an empty script merges or
// converts a set, e.g. `HHEd -d hmm0/flat -w hmm0/hmmdefs empty.hed list`).
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "tools/hhed.h"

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
    HHEdJob job;
    job.script_file = a.positional()[0];
    job.hmm_list = a.positional()[1];
    for (const OptionValue* h : a.all('H')) job.mmf_files.push_back(h->values[0]);
    job.hmm_dir = a.str_or('d', "");
    job.hmm_ext = a.str_or('x', "");
    job.out_mmf = a.str_or('w', "");
    job.out_dir = a.str_or('M', "");
    job.out_ext = a.str_or('o', "");
    job.binary = a.has('B');
    run_hhed(job, a.config(), r);
    return 0;
  });
}
