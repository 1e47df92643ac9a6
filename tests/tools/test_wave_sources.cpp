// Every tool that reads data codes waveforms on the fly (SOURCEFORMAT = WAV
// with a coded TARGETKIND): HCompV, HInit, HRest, HERest and HVite give the
// same models and transcriptions from the waveforms as from the files
// HCopy codes from them. (HCompV against HTK itself: test_hcopy_wave.)
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/testing.h"

using namespace ghtk::test;
namespace fs = std::filesystem;

namespace {

std::string frontend(const std::string& rel) { return source("tests/golden/frontend/" + rel); }

struct Corpus {
  TempDir d;
  Corpus() {
    fs::create_directory_symlink(frontend("in"), d / "in");
    fs::create_directories(d / "mfc");
    spit(d / "wave.cfg", slurp(frontend("cfg/mfcc_0_d_a.cfg")));
    spit(d / "parm.cfg", "TARGETKIND = MFCC_0_D_A\n");
    std::string wav_scp, mfc_scp, mlf = "#!MLF!#\n";
    for (const char* f : {"speech16k", "tonenoise16k", "speech8k"}) {
      // The 8 kHz file at the 16 kHz frame rate codes to the same kind.
      const RunResult r = run(tool("HCopy") + " -C wave.cfg in/" + f + ".wav mfc/" + f + ".mfc",
                              d.path());
      EXPECT_EQ(r.status, 0) << r.err;
      wav_scp += std::string("in/") + f + ".wav\n";
      mfc_scp += std::string("mfc/") + f + ".mfc\n";
      mlf += std::string("\"*/") + f + ".lab\"\nw\n.\n";
    }
    spit(d / "wav.scp", wav_scp);
    spit(d / "mfc.scp", mfc_scp);
    spit(d / "words.mlf", mlf);
    std::string proto = slurp(frontend("cfg/proto"));
    proto.replace(proto.find("\"proto\""), 7, "\"w\"");
    spit(d / "w", proto);
    spit(d / "list", "w\n");
    spit(d / "dict", "w w\n");
    spit(d / "net", "VERSION=1.0\nN=3 L=2\nI=0 W=!NULL\nI=1 W=w\nI=2 W=!NULL\nJ=0 S=0 E=1\nJ=1 S=1 E=2\n");
  }
  // Runs `args` (with CFG, SCP and OUT placeholders) on both sources and
  // returns the two output directories.
  void same_from_both(const std::string& tool_name, const std::string& args,
                      const std::vector<std::string>& outputs) {
    for (const char* kind : {"wav", "mfc"}) {
      fs::create_directories(d / (std::string("out_") + kind));
      std::string a = args;
      auto put = [&](const std::string& key, const std::string& v) {
        for (size_t p; (p = a.find(key)) != std::string::npos;) a.replace(p, key.size(), v);
      };
      put("CFG", kind == std::string("wav") ? "wave.cfg" : "parm.cfg");
      put("SCP", std::string(kind) + ".scp");
      put("OUT", std::string("out_") + kind);
      const RunResult r = run(tool(tool_name) + " " + a, d.path());
      ASSERT_EQ(r.status, 0) << tool_name << " " << a << "\n" << r.err;
    }
    for (const std::string& o : outputs)
      EXPECT_EQ(slurp(d / ("out_wav/" + o)), slurp(d / ("out_mfc/" + o))) << tool_name << " " << o;
  }
};

}  // namespace

TEST(WaveSources, TrainingAndRecognitionToolsCodeOnTheFly) {
  Corpus c;
  c.same_from_both("HCompV", "-C CFG -f 0.01 -m -S SCP -M OUT w", {"w", "vFloors"});
  c.same_from_both("HInit", "-C CFG -S SCP -M OUT w", {"w"});
  c.same_from_both("HRest", "-C CFG -S SCP -M OUT w", {"w"});
  c.same_from_both("HERest", "-C CFG -S SCP -I words.mlf -H w -M OUT list", {"w"});
  c.same_from_both("HVite", "-C CFG -S SCP -H w -l '*' -i OUT/rec.mlf -w net dict list",
                   {"rec.mlf"});
}
