// HTK's exit status and error frames on each tool's common failures: a
// missing config, -S list, -H file, model file, HMM list, MLF, label file,
// data file, dictionary, network, edit script or language model; a word
// missing from the dictionary, a label with no model; an output directory
// that does not exist. The status (the outermost code modulo 256) and the
// last frames were read from HTK 3.4.1 on the same failures, in a directory
// laid out as here; GraspHTK's frames add the file or the system's reason
// where HTK's leave them out, the network and dictionary of a missing word,
// the MLFs searched for a missing transcription.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/testing.h"

using namespace ghtk::test;
namespace fs = std::filesystem;

namespace {

struct Failure {
  const char* command;  // run in the directory made by failure_dir()
  int code;             // HTK's outermost code
  const char* frames;   // the last frames, as printed
};

// The golden recipe's files (config, lists, models, networks) and corpus,
// plus short lists and broken inputs, under their names in the commands.
void failure_dir(const TempDir& d) {
  for (const auto& e : fs::directory_iterator(golden("htk")))
    fs::create_symlink(e.path(), d / e.path().filename().string());
  fs::create_symlink(golden("corpus"), d / "corpus");
  fs::create_directory(d / "out");
  const std::string models = slurp(golden("htk/models.lst"));
  size_t cut = 0;
  for (int i = 0; i < 5; ++i) cut = models.find('\n', cut) + 1;
  spit(d / "short.lst", models.substr(0, cut));
  const std::string dict = slurp(golden("htk/dict"));
  spit(d / "short.dict", dict.substr(0, dict.find('\n') + 1));
  spit(d / "short.mlf", "#!MLF!#\n\"*/u1_test_001.lab\"\nSIL\n.\n");
  const std::string train = slurp(golden("htk/train.scp"));
  size_t three = 0;
  for (int i = 0; i < 3; ++i) three = train.find('\n', three) + 1;
  spit(d / "bad.scp", train.substr(0, three) + "corpus/data/nosuch.usr\n");
  spit(d / "empty.led", "");
  spit(d / "ex.led", "EX\n");
}

const Failure kFailures[] = {
      {"HList -C nosuch.cfg x", 76,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+1100]  HList: InitShell failed\n"},
      {"HList nosuch.usr", 86,
       "  ERROR [+1110]  IsWave: cannot open File nosuch.usr\n"},
      {"HList -S nosuch.scp", 76,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+1100]  HList: InitShell failed\n"},
      {"HCopy -C nosuch.cfg a b", 232,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+1000]  HCopy: InitShell failed\n"},
      {"HCopy -C config nosuch.usr out.usr", 26,
       "  ERROR [+6313]  OpenAsChannel: OpenParmChannel failed\n"
       "  ERROR [+6316]  OpenBuffer: OpenAsChannel failed\n"
       "  ERROR [+1050]  OpenParmFile: Config parameters invalid\n"},
      {"HCopy -C config -S nosuch.scp", 232,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+1000]  HCopy: InitShell failed\n"},
      {"HCompV -C nosuch.cfg -S train.scp -M out proto/lr9", 208,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+2000]  HCompV: InitShell failed\n"},
      {"HCompV -C config -S nosuch.scp -M out proto/lr9", 208,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+2000]  HCompV: InitShell failed\n"},
      {"HCompV -C config -S train.scp -M out nosuch", 236,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch\n"
       "  ERROR [+7010]  LoadHMMSet: Can't find file nosuch\n"
       "  ERROR [+2028]  Initialise: LoadHMMSet failed\n"},
      {"HCompV -C config -S train.scp -M nosuchdir proto/lr9", 219,
       "  ERROR [+7011]  SaveHMMSet: Cannot create HMM file nosuchdir/lr9 (No such file or directory)\n"
       "  ERROR [+2011]  SaveModel: SaveHMMSet failed\n"},
      {"HCompV -C config -M out proto/lr9 nosuch.usr", 2,
       "  ERROR [+6313]  OpenAsChannel: OpenParmChannel failed\n"
       "  ERROR [+6316]  OpenBuffer: OpenAsChannel failed\n"
       "  ERROR [+2050]  LoadFile: Config parameters invalid\n"},
      {"HInit -C nosuch.cfg -S train.scp -M out proto/lr9", 52,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+2100]  HInit: InitShell failed\n"},
      {"HInit -C config -H nosuch -S train.scp -M out proto/lr9", 80,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch\n"
       "  ERROR [+7010]  LoadAllMacros: Can't open file nosuch\n"
       "  ERROR [+2128]  Initialise: LoadHMMSet failed\n"},
      {"HInit -C config -S nosuch.scp -M out proto/lr9", 52,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+2100]  HInit: InitShell failed\n"},
      {"HInit -C config -H hmm0/macros -S train.scp -M out nosuch", 80,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch\n"
       "  ERROR [+7010]  LoadHMMSet: Can't find file nosuch\n"
       "  ERROR [+2128]  Initialise: LoadHMMSet failed\n"},
      {"HInit -C config -H hmm0/macros -I nosuch.mlf -l PoS -S train.scp -M out proto/lr9", 110,
       "  ERROR [+6510]  LoadMasterFile: cannot open MLF nosuch.mlf\n"},
      {"HInit -C config -H hmm0/macros -I corpus/ref.mlf -l NOSUCHLAB -S train.scp -M out proto/lr9", 73,
       "  ERROR [+2121]  HInit: Too Few Observation Sequences [0]\n"},
      {"HRest -C nosuch.cfg -S train.scp -M out hmm1/PoS", 152,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+2200]  HRest: InitShell failed\n"},
      {"HRest -C config -H nosuch -S train.scp -M out hmm1/PoS", 80,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch\n"
       "  ERROR [+7010]  LoadAllMacros: Can't open file nosuch\n"
       "  ERROR [+2128]  Initialise1: LoadHMMSet failed\n"},
      {"HRest -C config -H hmm0/macros -S nosuch.scp -M out hmm1/PoS", 152,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+2200]  HRest: InitShell failed\n"},
      {"HRest -C config -H hmm0/macros -I corpus/ref.mlf -l PoS -S train.scp -M out nosuch", 80,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch\n"
       "  ERROR [+7010]  LoadHMMSet: Can't find file nosuch\n"
       "  ERROR [+2128]  Initialise1: LoadHMMSet failed\n"},
      {"HRest -C config -H hmm0/macros -I nosuch.mlf -l PoS -S train.scp -M out hmm1/PoS", 110,
       "  ERROR [+6510]  LoadMasterFile: cannot open MLF nosuch.mlf\n"},
      {"HRest -C config -H hmm0/macros -I corpus/ref.mlf -l NOSUCHLAB -S train.scp -M out hmm1/PoS", 173,
       "  ERROR [+2221]  HRest: Too Few Training Examples [0]\n"},
      {"HERest -C nosuch.cfg -H hmm10/hmmdefs -S train.scp -I corpus/ref.mlf -M out models.lst", 252,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+2300]  HERest: InitShell failed\n"},
      {"HERest -C config -H hmm10/hmmdefs -S nosuch.scp -I corpus/ref.mlf -M out models.lst", 252,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+2300]  HERest: InitShell failed\n"},
      {"HERest -C config -H hmm10/hmmdefs -S train.scp -I corpus/ref.mlf -M out nosuch.lst", 17,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.lst\n"
       "  ERROR [+7010]  InitHMMSet: Can't open list file nosuch.lst\n"
       "  ERROR [+2321]  Initialise: MakeHMMSet failed\n"},
      {"HERest -C config -H hmm10/hmmdefs -S train.scp -I nosuch.mlf -M out models.lst", 110,
       "  ERROR [+6510]  LoadMasterFile: cannot open MLF nosuch.mlf\n"},
      {"HERest -C config -H hmm10/hmmdefs -S train.scp -I corpus/ref.mlf -M out short.lst", 153,
       "  ERROR [+7321]  CreateInsts: Unknown label SIL\n"},
      {"HERest -C config -H hmm10/hmmdefs -S train.scp -M out models.lst", 110,
       "  ERROR [+6510]  LOpen: Unable to open label file corpus/data/u1_train_001.lab\n"},
      {"HVite -C nosuch.cfg -H hmm10/hmmdefs -S test.scp -w grasp.slf dict models.lst", 128,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+3200]  HVite: InitShell failed\n"},
      {"HVite -C config -H hmm10/hmmdefs -S nosuch.scp -w grasp.slf dict models.lst", 128,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+3200]  HVite: InitShell failed\n"},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -w nosuch.slf dict models.lst", 138,
       "  ERROR [+3210]  DoRecognition: Cannot open Word Net file nosuch.slf\n"},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -w grasp.slf nosuch.dict models.lst", 141,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.dict\n"
       "  ERROR [+8010]  ReadDict: Can't open file nosuch.dict\n"
       "  ERROR [+3213]  Main: ReadDict failed\n"},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -w grasp.slf dict short.lst", 39,
       "  ERROR [+8231]  GetHCIModel: Cannot find hmm [???-]SIL[+???]\n"},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -a -I nosuch.mlf dict models.lst", 110,
       "  ERROR [+6510]  LoadMasterFile: cannot open MLF nosuch.mlf\n"},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -a -I short.mlf dict models.lst", 110,
       "  ERROR [+6510]  LOpen: Unable to open label file corpus/data/u1_test_002.lab (no entry in short.mlf)\n"},
      {"HHEd -C nosuch.cfg -H hmm10/hmmdefs -M out empty.hed models.lst", 40,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+2600]  HHEd: InitShell failed\n"},
      {"HHEd -H hmm10/hmmdefs -M out nosuch.hed models.lst", 50,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.hed\n"
       "  ERROR [+2610]  DoEdit: Can't open file nosuch.hed\n"},
      {"HHEd -H hmm10/hmmdefs -M out empty.hed nosuch.lst", 68,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.lst\n"
       "  ERROR [+7010]  InitHMMSet: Can't open list file nosuch.lst\n"
       "  ERROR [+2628]  Initialise: MakeHMMSet failed\n"},
      {"HLEd -C nosuch.cfg -i out.mlf empty.led corpus/ref.mlf", 176,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+1200]  HLEd: InitShell failed\n"},
      {"HLEd -i out.mlf nosuch.led corpus/ref.mlf", 186,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.led\n"
       "  ERROR [+1210]  ReadScript: Can't open file nosuch.led\n"},
      {"HLEd -i out.mlf -S nosuch.scp empty.led", 176,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+1200]  HLEd: InitShell failed\n"},
      {"HLEd -i out.mlf empty.led nosuch.lab", 110,
       "  ERROR [+6510]  LOpen: Unable to open label file nosuch.lab\n"},
      {"HLEd -i out.mlf -d nosuch.dict ex.led corpus/ref.mlf", 189,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.dict\n"
       "  ERROR [+8010]  ReadDict: Can't open file nosuch.dict\n"
       "  ERROR [+1213]  HLEd: ReadDict failed\n"},
      {"HResults -C nosuch.cfg -I corpus/ref.mlf models.lst rec.mlf", 228,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+3300]  HResults: InitShell failed\n"},
      {"HResults -I corpus/ref.mlf nosuch.lst rec.mlf", 238,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.lst\n"
       "  ERROR [+3310]  ReadHMMList: Can't open file nosuch.lst\n"},
      {"HResults -I nosuch.mlf models.lst rec.mlf", 110,
       "  ERROR [+6510]  LoadMasterFile: cannot open MLF nosuch.mlf\n"},
      {"HResults -I corpus/ref.mlf models.lst nosuch.mlf", 110,
       "  ERROR [+6510]  LOpen: Unable to open label file nosuch.mlf (no entry in corpus/ref.mlf)\n"},
      {"HResults -I short.mlf models.lst rec.mlf", 110,
       "  ERROR [+6510]  LOpen: Unable to open label file corpus/data/u1_test_002.lab (no entry in short.mlf, rec.mlf)\n"},
      {"HResults -S nosuch.scp -I corpus/ref.mlf models.lst", 228,
       "  ERROR [+5010]  SetScriptFile: Cannot open script file nosuch.scp\n"
       "  ERROR [+5020]  InitShell: SetScriptFile failed on file nosuch.scp\n"
       "  ERROR [+3300]  HResults: InitShell failed\n"},
      {"HParse -C nosuch.cfg grasp.gram out.slf", 28,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+3100]  HParse: InitShell failed\n"},
      {"HParse nosuch.gram out.slf", 38,
       "  ERROR [+3110]  InitScan: Cannot open Network Defn file nosuch.gram\n"},
      {"HParse grasp.gram nosuchdir/out.slf", 39,
       "  ERROR [+3111]  SaveLattice : Cannot create new lattice file  nosuchdir/out.slf (No such file or directory)\n"},
      {"HBuild -C nosuch.cfg models.lst out.slf", 184,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+3000]  HBuild: InitShell failed\n"},
      {"HBuild nosuch.lst out.slf", 197,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.lst\n"
       "  ERROR [+8010]  ReadDict: Can't open file nosuch.lst\n"
       "  ERROR [+3013]  HBuild: ReadDict failed\n"},
      {"HBuild -n nosuch.bg models.lst out.slf", 174,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.bg\n"
       "  ERROR [+8110]  ReadLModel: Can't open file nosuch.bg\n"},
      {"HSGen -C nosuch.cfg grasp.slf dict", 72,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+3400]  HSGen: InitShell failed\n"},
      {"HSGen nosuch.slf dict", 82,
       "  ERROR [+3410]  GenSentences: Can't open lattice file nosuch.slf\n"},
      {"HSGen grasp.slf nosuch.dict", 85,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.dict\n"
       "  ERROR [+8010]  ReadDict: Can't open file nosuch.dict\n"
       "  ERROR [+3413]  GenSentences: ReadDict failed\n"},
      {"HSGen grasp.slf short.dict", 82,
       "  ERROR [+8251]  ReadLattice: Word SIL not in dict (network grasp.slf, dictionary short.dict)\n"
       "  ERROR [+3410]  GenSentences: ReadLattice failed\n"},
      {"HInit -C config -H hmm0/macros -I corpus/ref.mlf -l PoS -S train.scp -M nosuchdir proto/lr9", 73,
       "  ERROR [+2121]  HInit: Too Few Observation Sequences [2]\n"},
      {"HRest -C config -H hmm0/macros -I corpus/ref.mlf -l PoS -S train.scp -M nosuchdir hmm1/PoS", 173,
       "  ERROR [+2221]  HRest: Too Few Training Examples [2]\n"},
      {"HHEd -H hmm10/hmmdefs -M nosuchdir empty.hed models.lst", 51,
       "  ERROR [+7011]  SaveHMMSet: Cannot create MMF file nosuchdir/hmmdefs (No such file or directory)\n"
       "  ERROR [+2611]  DoEdit: SaveHMMSet failed\n"},
      {"HERest -C config -H hmm10/hmmdefs -S bad.scp -I corpus/ref.mlf -M out models.lst", 110,
       "  ERROR [+6510]  LOpen: Unable to open label file corpus/data/nosuch.lab (no entry in corpus/ref.mlf)\n"},
      {"HVite -C config -H hmm10/hmmdefs -S bad.scp -w grasp.slf dict models.lst", 178,
       "  ERROR [+6313]  OpenAsChannel: OpenParmChannel failed\n"
       "  ERROR [+6316]  OpenBuffer: OpenAsChannel failed\n"
       "  ERROR [+3250]  ProcessFile: Config parameters invalid\n"},
      {"HInit -C config -H hmm0/macros -I corpus/ref.mlf -l PoS -S bad.scp -M out proto/lr9", 102,
       "  ERROR [+6313]  OpenAsChannel: OpenParmChannel failed\n"
       "  ERROR [+6316]  OpenBuffer: OpenAsChannel failed\n"
       "  ERROR [+2150]  LoadFile: Config parameters invalid\n"},
      {"HRest -C config -H hmm0/macros -I corpus/ref.mlf -l PoS -S bad.scp -M out hmm1/PoS", 202,
       "  ERROR [+6313]  OpenAsChannel: OpenParmChannel failed\n"
       "  ERROR [+6316]  OpenBuffer: OpenAsChannel failed\n"
       "  ERROR [+2250]  LoadFile: Config parameters invalid\n"},
      {"HCompV -C config -S bad.scp -M out proto/lr9", 2,
       "  ERROR [+6313]  OpenAsChannel: OpenParmChannel failed\n"
       "  ERROR [+6316]  OpenBuffer: OpenAsChannel failed\n"
       "  ERROR [+2050]  LoadFile: Config parameters invalid\n"},
      {"HList -C config -S bad.scp", 126,
       "  ERROR [+6313]  OpenAsChannel: OpenParmChannel failed\n"
       "  ERROR [+6316]  OpenBuffer: OpenAsChannel failed\n"
       "  ERROR [+1150]  ListParms: Config parameters invalid\n"},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -a -I corpus/ref.mlf short.dict models.lst", 28,
       "  ERROR [+8220]  LatticeFromLabels: Word SIL not defined in dictionary\n"},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -a -I corpus/ref.mlf dict short.lst", 39,
       "  ERROR [+8231]  GetHCIModel: Cannot find hmm [???-]SIL[+???]\n"},
      {"HERest -C config -H hmm10/hmmdefs -S train.scp -I short.mlf -M out models.lst", 110,
       "  ERROR [+6510]  LOpen: Unable to open label file corpus/data/u1_train_001.lab (no entry in short.mlf)\n"},
      {"HERest -C nosuch.cfg -H nosuch -S train.scp -I nosuch.mlf -M out models.lst", 252,
       "  ERROR [+5010]  ReadConfigFile: Can't open file nosuch.cfg\n"
       "  ERROR [+5020]  InitShell: ReadConfigFile failed on file nosuch.cfg\n"
       "  ERROR [+2300]  HERest: InitShell failed\n"},
      {"HERest -C config -H nosuch -S train.scp -I nosuch.mlf -M out models.lst", 110,
       "  ERROR [+6510]  LoadMasterFile: cannot open MLF nosuch.mlf\n"},
      {"HVite -C config -H nosuch -S test.scp -a -I nosuch.mlf dict models.lst", 110,
       "  ERROR [+6510]  LoadMasterFile: cannot open MLF nosuch.mlf\n"},
      {"HCopy -C config corpus/data/u1_test_001.usr nosuchdir/out.usr", 246,
       "  ERROR [+6311]  SaveBuffer: cannot create file nosuchdir/out.usr (No such file or directory)\n"
       "  ERROR [+1014]  PutTargetFile: Could not save parm file nosuchdir/out.usr\n"},
      {"HLEd -l nosuchdir empty.led corpus/data/../../htk/rec.mlf", 190,
       "  ERROR [+6511]  LSave: Unable to create label file nosuchdir/u1_test_001.lab (No such file or directory)\n"
       "  ERROR [+1214]  EditFile: Cannot save file nosuchdir/u1_test_001.lab\n"},
      {"HLEd -i nosuchdir/out.mlf empty.led corpus/ref.mlf", 190,
       "  ERROR [+6511]  SaveToMasterfile: Unable to create MLF file nosuchdir/out.mlf (No such file or directory)\n"
       "  ERROR [+1214]  HCopy: Cannot write to MLF\n"},
      {"HERest -C config -H hmm10/hmmdefs -M out -p 0 models.lst nosuch.acc", 198,
       "  ERROR [+5010]  InitSource: Cannot open source file nosuch.acc\n"
       "  ERROR [+7110]  LoadAccs: Can't open file nosuch.acc\n"},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -w grasp.slf short.dict models.lst", 3210,
       "  ERROR [+8251]  ReadLattice: Word SIL not in dict (network grasp.slf, dictionary short.dict)\n"
       "  ERROR [+3210]  DoAlignment: ReadLattice failed\n"},
      {"HBuild -x nosuch.slf models.lst out.slf", 3010,
       "  ERROR [+3010]  LoadLattice : Cannot open lattice file nosuch.slf\n"},
      {"HBuild -x grasp.slf short.dict out.slf", 3010,
       "  ERROR [+8251]  ReadLattice: Word SIL not in dict (network grasp.slf, dictionary short.dict)\n"
       "  ERROR [+3010]  LoadLattice : ReadLattice failed\n"},
};

}  // namespace

TEST(ExitCodes, AsHtkOnCommonFailures) {
  TempDir d;
  failure_dir(d);
  for (const Failure& f : kFailures) {
    RunResult r = run(f.command, d.path());
    EXPECT_EQ(r.status, f.code % 256) << f.command << "\n" << r.err;
    EXPECT_NE(r.err.find(f.frames), std::string::npos) << f.command << "\n" << r.err;
    EXPECT_FALSE(fs::exists(d / "out.mlf") || fs::exists(d / "out.slf") || fs::exists(d / "out.usr"))
        << f.command;
  }
}

// HTK prints these errors and exits 0, having written nothing; GraspHTK
// stops with the error's status.
TEST(ExitCodes, OutputThatCannotBeCreatedIsAFailure) {
  TempDir d;
  failure_dir(d);
  const Failure better[] = {
      {"HERest -C config -H hmm10/hmmdefs -S bad3.scp -I corpus/ref.mlf -M nosuchdir models.lst",
       7011, "  ERROR [+7011]  SaveHMMSet: Cannot create MMF file nosuchdir/hmmdefs ("},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -w grasp.slf -i nosuchdir/out.mlf dict "
       "models.lst",
       6511, "  ERROR [+6511]  SaveToMasterfile: Unable to create MLF file nosuchdir/out.mlf ("},
      {"HVite -C config -H hmm10/hmmdefs -S test.scp -w grasp.slf -l nosuchdir dict models.lst",
       6511, "  ERROR [+6511]  LSave: Unable to create label file nosuchdir/u1_test_001.rec ("},
  };
  spit(d / "bad3.scp", slurp(d / "bad.scp").substr(0, slurp(d / "bad.scp").rfind("corpus/data/nosuch")));
  for (const Failure& f : better) {
    RunResult r = run(f.command, d.path());
    EXPECT_EQ(r.status, f.code % 256) << f.command << "\n" << r.err;
    EXPECT_NE(r.err.find(f.frames), std::string::npos) << f.command << "\n" << r.err;
  }
}
