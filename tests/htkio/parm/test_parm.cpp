// Parameter files against HTK 3.4.1's own outputs (formats/hcopy).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "htkio/base/error.h"
#include "htkio/parm/parm.h"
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
    if (b != LPDELCEP) {
      EXPECT_EQ(kind_from_string(kind_to_string(b)), b);
    }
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

namespace {

Observations make_obs(ParmKind kind, int frames, int dim, unsigned seed) {
  Observations o;
  o.kind = kind;
  o.sample_period = 250000;
  o.data.resize(frames, dim);
  for (int r = 0; r < frames; ++r)
    for (int j = 0; j < dim; ++j)
      o.data(r, j) = float(((r * 31 + j * 17 + int(seed)) % 97) - 40) / 7.0f;
  return o;
}

Observations write_read(const Observations& o, const std::string& cfg_text) {
  ghtk::test::TempDir d;
  Config c = config_of(cfg_text);
  write_observations(d / "x.htk", o, c);
  return read_observations(d / "x.htk", c);
}

}  // namespace

TEST(ParmRoundTrip, EveryBaseKindAndStorage) {
  for (ParmKind base : {LPC, LPREFC, LPCEPSTRA, MFCC, FBANK, MELSPEC, USER, PLP, ANON}) {
    for (ParmKind q : {ParmKind(0), ParmKind(HASENERGY), ParmKind(HASENERGY | HASDELTA),
                       ParmKind(HASZEROC | HASDELTA | HASACCS), ParmKind(HASDELTA | HASACCS | HASTHIRD)}) {
      Observations o = make_obs(base | q, 9, 12, base + q);
      if (base == LPREFC) o.data /= 10.0f;  // reflection coefficients lie in (-1, 1)
      for (const char* cfg : {"SAVEWITHCRC = F\n", "SAVEWITHCRC = T\n", "NATURALWRITEORDER = T\nNATURALREADORDER = T\n"}) {
        Observations back = write_read(o, cfg);
        EXPECT_EQ(back.kind, o.kind) << kind_to_string(o.kind) << " " << cfg;
        EXPECT_EQ(back.sample_period, o.sample_period);
        EXPECT_TRUE(back.data == o.data) << kind_to_string(o.kind) << " " << cfg;
      }
      Observations c = write_read(o, "SAVECOMPRESSED = T\n");
      EXPECT_EQ(c.kind, o.kind) << kind_to_string(o.kind);
      ASSERT_EQ(c.dim(), o.dim());
      // LPREFC is stored as IREFC (fixed scale 32767), the rest per component.
      float tol = base == LPREFC ? 1.0f / 32767.0f : 0.0f;
      for (int j = 0; j < o.dim(); ++j) {
        float range = o.data.col(j).maxCoeff() - o.data.col(j).minCoeff();
        EXPECT_LE((c.data.col(j) - o.data.col(j)).cwiseAbs().maxCoeff(),
                  std::max(tol, range / 65534.0f) * 1.01f + 1e-6f);
      }
    }
  }
}

TEST(ParmRoundTrip, DiscreteAndWaveform) {
  Observations d = make_obs(DISCRETE, 5, 2, 1);
  d.data = d.data.array().round();
  EXPECT_TRUE(write_read(d, "").data == d.data);
  Observations w = make_obs(WAVEFORM, 40, 1, 2);
  w.data = (w.data * 100.0f).array().round();
  Observations back = write_read(w, "");
  EXPECT_EQ(back.kind, WAVEFORM);
  EXPECT_TRUE(back.data == w.data);
}

TEST(ParmConvert, RegressionFormulaWithRepeatedEdges) {
  // x = t^2 for 6 frames; delta window 2: sum_k k (x[t+k]-x[t-k]) / 10 with
  // the first/last frame repeated beyond the ends.
  Observations o;
  o.kind = USER;
  o.sample_period = 100000;
  o.data.resize(6, 1);
  for (int t = 0; t < 6; ++t) o.data(t, 0) = float(t * t);
  auto x = [&](int t) { return double(std::clamp(t, 0, 5) * std::clamp(t, 0, 5)); };
  Observations d = convert_observations(o, USER | HASDELTA, config_of(""), "t");
  ASSERT_EQ(d.dim(), 2);
  for (int t = 0; t < 6; ++t) {
    double want = (1 * (x(t + 1) - x(t - 1)) + 2 * (x(t + 2) - x(t - 2))) / 10.0;
    EXPECT_NEAR(d.data(t, 1), want, 1e-6) << t;
    EXPECT_EQ(d.data(t, 0), o.data(t, 0));
  }
  // Window 1 and simple differences.
  Observations w1 = convert_observations(o, USER | HASDELTA, config_of("DELTAWINDOW = 1\n"), "t");
  Observations sd = convert_observations(
      o, USER | HASDELTA, config_of("SIMPLEDIFFS = T\nDELTAWINDOW = 3\n"), "t");
  for (int t = 0; t < 6; ++t) {
    EXPECT_NEAR(w1.data(t, 1), (x(t + 1) - x(t - 1)) / 2.0, 1e-6);
    EXPECT_NEAR(sd.data(t, 1), (x(t + 3) - x(t - 3)) / 6.0, 1e-6);
  }
  // Accelerations are the regression of the deltas; thirds of the accs.
  Observations dat = convert_observations(o, USER | HASDELTA | HASACCS | HASTHIRD,
                                          config_of("ACCWINDOW = 1\nTHIRDWINDOW = 1\n"), "t");
  ASSERT_EQ(dat.dim(), 4);
  for (int t = 0; t < 6; ++t) {
    auto del = [&](int s) { return dat.data(std::clamp(s, 0, 5), 1); };
    auto acc = [&](int s) { return dat.data(std::clamp(s, 0, 5), 2); };
    EXPECT_NEAR(dat.data(t, 2), (del(t + 1) - del(t - 1)) / 2.0, 1e-5);
    EXPECT_NEAR(dat.data(t, 3), (acc(t + 1) - acc(t - 1)) / 2.0, 1e-5);
  }
}

TEST(ParmConvert, ZeroMeanEnergySuppressionAndRemoval) {
  Observations o = make_obs(MFCC | HASENERGY, 7, 4, 3);  // 3 cepstra + energy
  Observations z = convert_observations(o, MFCC | HASENERGY | HASZEROM, config_of(""), "t");
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(z.data.col(j).mean(), 0.0, 1e-5);
  EXPECT_TRUE(z.data.col(3) == o.data.col(3));  // energy is not zero-meaned
  Observations n = convert_observations(o, MFCC | HASENERGY | HASDELTA | HASNULLE,
                                        config_of(""), "t");
  ASSERT_EQ(n.dim(), 7);  // 3 + dE... : 8 components minus the static energy
  Observations full = convert_observations(o, MFCC | HASENERGY | HASDELTA, config_of(""), "t");
  EXPECT_TRUE(n.data.leftCols(3) == full.data.leftCols(3));
  EXPECT_TRUE(n.data.rightCols(4) == full.data.rightCols(4));
  // Removing qualifiers: MFCC_E_D -> MFCC keeps the 3 cepstra.
  Observations m = convert_observations(full, MFCC, config_of(""), "t");
  EXPECT_TRUE(m.data == o.data.leftCols(3));
  Observations e = convert_observations(full, MFCC | HASENERGY, config_of(""), "t");
  EXPECT_TRUE(e.data == o.data);
}

TEST(ParmRead, ExtendedNameSegmentAndLogicalName) {
  Config none;
  Observations all = read_observations(corpus("u1_train_005"), none);
  Observations seg = read_observations("x=" + corpus("u1_train_005") + "[5,9]", none);
  EXPECT_TRUE(seg.data == all.data.middleRows(5, 5));
  Observations tail = read_observations(corpus("u1_train_005") + "[190,-1]", none);
  EXPECT_EQ(tail.frames(), all.frames() - 190);
  ParmSource s = read_parm_source("logical=" + corpus("u1_train_005") + "[0,1]", none);
  EXPECT_EQ(s.name, "logical");
  // Compressed file segments skip the A/B vectors first.
  Observations c = read_observations(variant("u1_train_005", "compcrc") + "[3,4]", none);
  Observations call = read_observations(variant("u1_train_005", "compcrc"), none);
  EXPECT_TRUE(c.data == call.data.middleRows(3, 2));
}

TEST(ParmConvert, BaseKindChanges) {
  // FBANK_E (4 channels + energy) -> MFCC_E with NUMCEPS = 2, no liftering:
  // c_j = sqrt(2/N) sum_k f_k cos(pi j (k - 0.5) / N).
  Observations fb;
  fb.kind = FBANK | HASENERGY;
  fb.sample_period = 100000;
  fb.data.resize(1, 5);
  fb.data << 1.0f, 2.0f, 4.0f, 3.0f, 9.0f;
  Observations m = convert_observations(fb, MFCC | HASENERGY,
                                        config_of("NUMCEPS = 2\nCEPLIFTER = 0\n"), "t");
  ASSERT_EQ(m.dim(), 3);
  for (int j = 1; j <= 2; ++j) {
    double c = 0;
    for (int k = 1; k <= 4; ++k) c += fb.data(0, k - 1) * std::cos(M_PI * j * (k - 0.5) / 4);
    EXPECT_NEAR(m.data(0, j - 1), c * std::sqrt(0.5), 1e-5);
  }
  EXPECT_EQ(m.data(0, 2), 9.0f);  // energy carried over
  // Liftering multiplies c_j by 1 + L/2 sin(pi j / L).
  Observations l = convert_observations(fb, MFCC | HASENERGY,
                                        config_of("NUMCEPS = 2\nCEPLIFTER = 22\n"), "t");
  EXPECT_NEAR(l.data(0, 1), m.data(0, 1) * (1 + 11 * std::sin(M_PI * 2 / 22)), 1e-4);
  // MELSPEC -> FBANK is the log, floored at 1; and back.
  Observations mel;
  mel.kind = MELSPEC;
  mel.sample_period = 100000;
  mel.data.resize(1, 2);
  mel.data << 0.5f, 20.0f;
  Observations f = convert_observations(mel, FBANK, config_of(""), "t");
  EXPECT_FLOAT_EQ(f.data(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(f.data(0, 1), std::log(20.0f));
  // LPC -> LPREFC -> LPC is the identity (up to rounding).
  Observations lpc;
  lpc.kind = LPC;
  lpc.sample_period = 100000;
  lpc.data.resize(1, 3);
  lpc.data << -0.9f, 0.4f, -0.1f;
  Observations k = convert_observations(lpc, LPREFC, config_of(""), "t");
  Observations back = convert_observations(k, LPC, config_of(""), "t");
  EXPECT_LE((back.data - lpc.data).cwiseAbs().maxCoeff(), 1e-5f);
  EXPECT_THROW(convert_observations(fb, MFCC, config_of("NUMCEPS = 9\n"), "t"), HtkError);
}
