// Conversion of decoded parameter frames to a target kind, as HParm does
// when it loads a file as a table: DelQualifiers per frame, then
// AddQualifiers over the whole table (regression deltas with the first and
// last frames repeated at the edges, _Z mean removal, an input transform
// before or after them), then _N energy suppression when the observation
// is extracted.
#include <algorithm>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/parm/feature_xform.h"
#include "htkio/parm/parm.h"
#include "htkio/parm/parm_layout.h"
#include "htkio/parm/parm_xform.h"

namespace ghtk {
namespace {

// HTK's ValidConversion table: which base kinds can be coded from which.
bool valid_conversion(ParmKind src, ParmKind tgt) {
  static const char xmap[13][14] = {
      "0111001110000", "0111000000000", "0111000000000", "0111000000000", "0000100000000",
      "0111000000000", "0000001000000", "0000001110000", "0000001110000", "0000000001000",
      "0000000000100", "0000000000010", "0000000000000"};
  if (src == tgt) return true;
  if (base_kind(src) > ANON || base_kind(tgt) > ANON) return false;
  if (xmap[base_kind(src)][base_kind(tgt)] == '0') return false;
  if (base_kind(tgt) == DISCRETE) return (tgt & ~(BASEMASK | HASCRCC)) == 0;
  if (has(tgt, HASENERGY) && !has(src, HASENERGY)) return false;
  if (has(tgt, HASZEROC) && !has(src, HASZEROC)) return false;
  if (has(tgt, HASENERGY) && has(tgt, HASZEROC) && has(tgt, HASDELTA)) return false;
  if (has(tgt, HASENERGY) && has(tgt, HASZEROC) && has(tgt, HASNULLE)) return false;
  if (!has(tgt, HASDELTA) && has(tgt, HASACCS)) return false;
  if (has(tgt, HASNULLE) && !has(tgt, HASENERGY | HASZEROC)) return false;
  if (has(tgt, HASNULLE) && !has(tgt, HASDELTA)) return false;
  return true;
}

// HTK's Regress over a whole table (no margins): column block [si, si+d) of
// every row gets its regression written to [ti, ti+d), with rows beyond the
// ends replaced by the first/last row. Float arithmetic, as HTK.
void add_regression(FrameMatrix& m, int si, int ti, int d, int win, bool simple) {
  const int n = static_cast<int>(m.rows());
  if (n == 0 || d <= 0) return;
  float sigma_t2 = 0.0f;
  for (int t = 1; t <= win; ++t) sigma_t2 += float(t * t);
  sigma_t2 *= 2.0f;
  for (int r = 0; r < n; ++r) {
    float* out = m.row(r).data() + ti;
    if (simple) {
      const float* fw = m.row(std::min(r + win, n - 1)).data() + si;
      const float* bk = m.row(std::max(r - win, 0)).data() + si;
      for (int j = 0; j < d; ++j) out[j] = (fw[j] - bk[j]) / float(2 * win);
      continue;
    }
    for (int j = 0; j < d; ++j) out[j] = 0.0f;
    for (int t = 1; t <= win; ++t) {
      const float* fw = m.row(std::min(r + t, n - 1)).data() + si;
      const float* bk = m.row(std::max(r - t, 0)).data() + si;
      for (int j = 0; j < d; ++j) out[j] += float(t) * (fw[j] - bk[j]);
    }
    for (int j = 0; j < d; ++j) out[j] /= sigma_t2;
  }
}

// HTK's FZeroMean: mean in double, subtracted as float.
void zero_mean(FrameMatrix& m, int d) {
  const int n = static_cast<int>(m.rows());
  if (n == 0) return;
  for (int j = 0; j < d; ++j) {
    double sum = 0.0;
    for (int r = 0; r < n; ++r) sum += m(r, j);
    float mean = static_cast<float>(sum / n);
    m.col(j).array() -= mean;
  }
}

// A pre-qualifier transform: the statics mapped, in a table as wide as the
// vectors it will make once the qualifiers are added.
FrameMatrix statics_transformed(const FeatureXForm& xf, const FrameMatrix& m, int n_used,
                                ParmKind tgt) {
  FrameMatrix out(m.rows(), xf.output_size(tgt));
  out.setZero();
  out.leftCols(xf.rows) = apply_feature_xform(xf, m, n_used);
  return out;
}

int window(const Config& cfg, const char* name, const std::string& file) {
  long w = cfg.int_or("HPARM", name, 2);
  if (w < 1 || w > 1000)
    raise(6322, strf("AddQualifiers: %s = %ld out of range for %s", name, w, file.c_str()));
  return static_cast<int>(w);
}

}  // namespace

Observations convert_table(const Observations& src, ParmKind tgt, const Config& cfg,
                           const std::string& name, const FeatureXForm* xf) {
  ParmKind cur = src.kind;
  if (!valid_conversion(cur, tgt))
    raise(6322, strf("FillTabFromParm: cannot convert %s to %s in File %s",
                     kind_to_string(cur).c_str(), kind_to_string(tgt).c_str(), name.c_str()));
  Observations out;
  out.kind = tgt;
  out.sample_period = src.sample_period;
  // Same kind (ignoring _N, and _V, which only attaches a codebook) and no
  // input transform: the frames are used as stored.
  if ((cur & ~(HASNULLE | HASVQ)) == (tgt & ~(HASNULLE | HASVQ)) && !xf) {
    out.data = src.data;
    return out;
  }
  const int src_used = src.dim();
  const Spans ss = find_spans(cur, src_used);
  const int n_static = ss.s[1] - ss.s[0] + 1;
  const bool stat_x = base_kind(cur) != base_kind(tgt);
  // A change to cepstra makes NUMCEPS statics.
  const int num_ceps = static_cast<int>(cfg.int_or("HPARM", "NUMCEPS", 12));
  const bool to_cep = stat_x && (base_kind(tgt) == LPCEPSTRA || base_kind(tgt) == MFCC);
  const int tgt_used = total_comps(to_cep ? num_ceps : n_static, tgt);
  const int n = src.frames();

  // DelQualifiers, decided once for all frames: the source columns kept.
  std::vector<int> keep(src_used);
  for (int j = 0; j < src_used; ++j) keep[j] = j;
  {
    const bool e_x = has(cur, HASENERGY) && !has(tgt, HASENERGY);
    const bool z_x = has(cur, HASZEROC) && !has(tgt, HASZEROC);
    const bool base_x = stat_x || e_x || z_x;
    auto erase = [&](int from, int count) { keep.erase(keep.begin() + from, keep.begin() + from + count); };
    if (has(cur, HASACCS) && (base_x || !has(tgt, HASACCS))) {
      erase(ss.s[6], ss.s[7] - ss.s[6] + 1);
      cur &= ~HASACCS;
    }
    if (has(cur, HASDELTA) && (base_x || !has(tgt, HASDELTA))) {
      erase(ss.s[4], ss.s[5] - ss.s[4] + 1);
      cur &= ~HASDELTA;
    }
    if (e_x) {
      erase(ss.s[3], 1);
      cur &= ~HASENERGY;
    }
    if (z_x) {
      erase(ss.s[2], 1);
      cur &= ~HASZEROC;
    }
  }
  // XformBase on each row, then the row is cut to the target size (columns
  // beyond it, e.g. thirds the target lacks, are dropped as HTK's copy into
  // a target-sized row drops them).
  FrameMatrix m(n, tgt_used);
  m.setZero();
  const int n_keep = static_cast<int>(keep.size());
  int n_cvrt = std::min(n_keep, tgt_used);  // columns the conversion gives
  if (stat_x) {
    StaticTransform sx(cur, tgt, num_ceps,
                       static_cast<int>(cfg.int_or("HPARM", "CEPLIFTER", 22)));
    const Spans cs = find_spans(cur, n_keep);
    const int d = cs.s[1] - cs.s[0] + 1;
    std::vector<float> row(std::max(n_keep, tgt_used));
    for (int r = 0; r < n; ++r) {
      for (int j = 0; j < n_keep; ++j) row[j] = src.data(r, keep[j]);
      const int used = sx.apply(row.data(), d, n_keep);
      n_cvrt = std::min(used, tgt_used);
      for (int j = 0; j < n_cvrt; ++j) m(r, j) = row[j];
    }
  } else {
    for (int r = 0; r < n; ++r)
      for (int j = 0; j < n_cvrt; ++j) m(r, j) = src.data(r, keep[j]);
  }
  if (stat_x) cur = (cur & ~BASEMASK) | base_kind(tgt);

  // AddQualifiers on the table, with an input transform of the statics
  // first or of the final vectors last.
  if (xf) check_xform_source(*xf, cur);
  const bool pre_xform = xf && xf->pre_qual;
  if (pre_xform) m = statics_transformed(*xf, m, n_cvrt, tgt);
  const Spans ts = find_spans(tgt, pre_xform ? xf->output_size(tgt) : tgt_used);
  const bool simple = cfg.bool_or("HPARM", "SIMPLEDIFFS", false);
  if (has(tgt, HASDELTA) && !has(cur, HASDELTA)) {
    add_regression(m, std::max(ts.s[0], 0), ts.s[4], ts.s[5] - ts.s[4] + 1,
                   window(cfg, "DELTAWINDOW", name), simple);
    cur |= HASDELTA;
  }
  if (has(tgt, HASACCS) && !has(cur, HASACCS)) {
    add_regression(m, ts.s[4], ts.s[6], ts.s[7] - ts.s[6] + 1, window(cfg, "ACCWINDOW", name),
                   simple);
    cur |= HASACCS;
  }
  if (has(tgt, HASTHIRD) && !has(cur, HASTHIRD)) {
    add_regression(m, ts.s[6], ts.s[8], ts.s[9] - ts.s[8] + 1,
                   window(cfg, "THIRDWINDOW", name), simple);
    cur |= HASTHIRD;
  }
  if (has(tgt, HASZEROM) && !has(cur, HASZEROM)) {
    int d = ts.s[1] - ts.s[0] + 1;
    if (has(tgt, HASZEROC) && !has(cur, HASNULLE)) ++d;
    // Transformed statics: HTK no longer knows where they are and takes
    // the energy as well.
    if (pre_xform && has(tgt, HASENERGY) && !has(cur, HASNULLE)) ++d;
    zero_mean(m, d);
    cur |= HASZEROM;
  }
  if (xf && !xf->pre_qual) {
    check_xform_final(*xf, cur);
    m = apply_feature_xform(*xf, m, static_cast<int>(m.cols()));
  }
  out.data = std::move(m);
  return out;
}

int null_energy_column(ParmKind kind, int table_dim) {
  if (!has(kind, HASNULLE) || !has(kind, HASENERGY | HASZEROC)) return -1;
  return table_dim / num_energy(kind) - 1;
}

Observations convert_observations(const Observations& src, ParmKind tgt, const Config& cfg,
                                  const std::string& name, const FeatureXForm* xf) {
  return without_null_energy(convert_table(src, tgt, cfg, name, xf));
}

Observations without_null_energy(Observations t) {
  // _N: the observation drops the static energy (or c0).
  const int skip = null_energy_column(t.kind, t.dim());
  if (skip < 0) return t;
  const int n = t.frames(), d = t.dim();
  FrameMatrix e(n, d - 1);
  e.leftCols(skip) = t.data.leftCols(skip);
  e.rightCols(d - 1 - skip) = t.data.rightCols(d - 1 - skip);
  t.data = std::move(e);
  return t;
}

}  // namespace ghtk
