// Parameter files against HTK 3.4.1's own outputs (formats/hcopy).
#include <gtest/gtest.h>

#include "htkio/error.h"
#include "htkio/parm.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;
using ghtk::test::slurp;

namespace {

const char* kNames[] = {"u1_train_005", "u2_train_006"};

Config config_of(const std::string& text) {
  Config c;
  c.load_text(text, "test");
  return c;
}

std::string corpus(const std::string& name) { return golden("corpus/data/" + name + ".usr"); }
std::string variant(const std::string& name, const std::string& v) {
  return golden("formats/hcopy/" + name + "." + v + ".usr");
}

}  // namespace

TEST(ParmKind, StringsInHtkOrder) {
  EXPECT_EQ(kind_to_string(USER | HASDELTA | HASACCS), "USER_D_A");
  EXPECT_EQ(kind_to_string(MFCC | HASENERGY | HASNULLE | HASDELTA | HASACCS | HASTHIRD |
                           HASCOMPX | HASCRCC | HASZEROM | HASZEROC | HASVQ),
            "MFCC_E_D_N_A_T_C_K_Z_0_V");
  EXPECT_EQ(kind_from_string("USER_D_A"), USER | HASDELTA | HASACCS);
  EXPECT_EQ(kind_from_string("MFCC_A_D_E"), MFCC | HASENERGY | HASDELTA | HASACCS);
  EXPECT_EQ(kind_from_string("LPDELCEP"), LPCEPSTRA | HASDELTA);
  EXPECT_EQ(kind_from_string("ANON_D"), ANON | HASDELTA);
  for (ParmKind b = 0; b <= ANON; ++b)
    if (b != LPDELCEP) EXPECT_EQ(kind_from_string(kind_to_string(b)), b);
}

TEST(ParmKind, UnknownIsError) {
  try {
    kind_from_string("USER_Q");
    FAIL();
  } catch (const HtkError& e) {
    EXPECT_EQ(e.code(), 6370);
  }
  EXPECT_THROW(kind_from_string("FOO"), HtkError);
}

TEST(ParmRead, AllStoredVariantsDecodeToTheSource) {
  Config none;
  for (const char* n : kNames) {
    Observations src = read_observations(corpus(n), none);
    EXPECT_EQ(src.kind, USER);
    EXPECT_EQ(src.dim(), 33);
    EXPECT_EQ(src.sample_period, 100000);
    for (const char* v : {"plain", "crc"}) {
      Observations o = read_observations(variant(n, v), none);
      EXPECT_EQ(o.kind, USER) << v;
      EXPECT_TRUE(o.data == src.data) << n << " " << v;
    }
    Observations nat = read_observations(variant(n, "natural"),
                                         config_of("NATURALREADORDER = T\n"));
    EXPECT_TRUE(nat.data == src.data) << n;
    for (const char* v : {"comp", "compcrc"}) {
      Observations o = read_observations(variant(n, v), none);
      EXPECT_EQ(o.kind, USER);
      ASSERT_EQ(o.frames(), src.frames());
      // int16 quantisation: error at most half a step of the range.
      for (int j = 0; j < 33; ++j) {
        float range = src.data.col(j).maxCoeff() - src.data.col(j).minCoeff();
        EXPECT_LE((o.data.col(j) - src.data.col(j)).cwiseAbs().maxCoeff(),
                  range / 65534.0f + 1e-6f)
            << v << " col " << j;
      }
    }
  }
}

TEST(ParmRead, DeltaAccMatchesHtk) {
  Config da = config_of("TARGETKIND = USER_D_A\n");
  Config none;
  for (const char* n : kNames) {
    Observations ours = read_observations(corpus(n), da);
    Observations htk = read_observations(variant(n, "da"), none);
    EXPECT_EQ(ours.kind, USER | HASDELTA | HASACCS);
    ASSERT_EQ(ours.dim(), 99);
    ASSERT_EQ(ours.frames(), htk.frames());
    EXPECT_LE((ours.data - htk.data).cwiseAbs().maxCoeff(), 1e-6f) << n;
  }
}

TEST(ParmWrite, ByteIdenticalToHcopy) {
  Config none;
  for (const char* n : kNames) {
    Observations src = read_observations(corpus(n), none);
    EXPECT_EQ(encode_parm_file(src, false, false, false), slurp(variant(n, "plain")));
    EXPECT_EQ(encode_parm_file(src, false, true, false), slurp(variant(n, "crc")));
    EXPECT_EQ(encode_parm_file(src, false, false, true), slurp(variant(n, "natural")));
    EXPECT_EQ(encode_parm_file(src, true, false, false), slurp(variant(n, "comp")));
    EXPECT_EQ(encode_parm_file(src, true, true, false), slurp(variant(n, "compcrc")));
    Observations da = read_observations(corpus(n), config_of("TARGETKIND = USER_D_A\n"));
    std::string ours = encode_parm_file(da, false, false, false);
    std::string htk = slurp(variant(n, "da"));
    ASSERT_EQ(ours.size(), htk.size());
    EXPECT_EQ(ours.substr(0, 12), htk.substr(0, 12));
    EXPECT_EQ(ours, htk);  // float arithmetic as HTK: bit-identical
  }
}
