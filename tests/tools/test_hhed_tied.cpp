// HHEd's HK TIEDHS on HTKDemo's monTiedMixS1 models (JO 12 2.0, TI, HK)
// against HTK 3.4.1 (tests/golden/tiedmix/README.md): the -T 1 output and
// the MMF byte for byte; the conversions HTK does not implement.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

std::string data(const std::string& f) { return source("tests/golden/tiedmix/" + f); }

RunResult hhed(const TempDir& d, const std::string& script) {
  return run(tool("HHEd") + " -T 1 -d " + data("cont") + " -w out.mmf " + script + " " + data("list") + " 2>&1",
             d.path());
}

}  // namespace

TEST(HHEdTied, HkTiedhsAsHtk) {
  TempDir d;
  RunResult r = hhed(d, data("monTiedhsS1.hed"));
  EXPECT_EQ(r.status, 0);
  std::string want = slurp(data("hk.log"));
  EXPECT_EQ(r.out, want);
  EXPECT_EQ(slurp(d / "out.mmf"), slurp(data("tied_hk.mmf")));
}

TEST(HHEdTied, UnimplementedConversionsFailAsHtk) {
  TempDir d;
  run("printf 'HK DISCRETEHS\\n' > d.hed && printf 'HK FOO\\n' > f.hed", d.path());
  RunResult r = hhed(d, "d.hed");
  EXPECT_EQ(r.status, 2640 % 256);
  EXPECT_NE(r.out.find("SetHSetKindCommand: conversion to DISCRETEHS not implemented"), std::string::npos) << r.out;
  r = hhed(d, "f.hed");
  EXPECT_EQ(r.status, 2632 % 256);
  EXPECT_NE(r.out.find("SetHSetKindCommand: Unknown HMMSet kind FOO"), std::string::npos) << r.out;
}

// Decoding and training of these sets are not implemented yet: the tools
// stop with a clear error instead of a wrong result.
TEST(TiedDiscreteSets, HViteAndHERestRefuseThem) {
  TempDir d;
  const std::string demo = source("tests/golden/htkdemo/demo");
  run("printf 'TARGETKIND = MFCC_E_D\\n' > c.conf", d.path());
  for (const char* mmf : {"disc.mmf", "tied.mmf"}) {
    RunResult r = run(tool("HVite") + " -C c.conf -H " + data(mmf) + " -w " + demo + "/networks/monLattice -i out.mlf " +
                          demo + "/lists/bcpvocab " + demo + "/lists/bcplist " + demo + "/data/test/te1.mfc 2>&1",
                      d.path());
    EXPECT_EQ(r.status, 7071 % 256) << mmf;
    EXPECT_NE(r.out.find("tied-mixture and discrete HMM sets are not supported"), std::string::npos) << r.out;
  }
  RunResult r = run(tool("HERest") + " -C c.conf -H " + data("tied.mmf") + " -M . -L " + demo + "/labels/bcplabs/mon " +
                        demo + "/lists/bcplist " + demo + "/data/train/tr1.mfc 2>&1",
                    d.path());
  EXPECT_EQ(r.status, 7399 % 256);
  EXPECT_NE(r.out.find("HERest: tied-mixture and discrete HMM sets are not supported"), std::string::npos) << r.out;
}
