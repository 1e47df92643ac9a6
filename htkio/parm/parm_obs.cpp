#include "htkio/parm/parm_obs.h"

#include <algorithm>
#include <cstdio>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm_layout.h"

namespace ghtk {
namespace {

constexpr int kMargin = 6;  // width of the "N:" column

void pad(std::string& s) {
  while (static_cast<int>(s.size()) < kMargin) s += ' ';
}

// Appends item and wraps the line after items_per_line items, continuing
// with a blank margin if more items of this stream follow.
void put_item(std::string& out, const char* item, int& k, int items, bool more) {
  out += item;
  if (++k == items) {
    out += '\n';
    if (more) out += std::string(kMargin, ' ');
    k = 0;
  }
}

// HTK's standard split (SetStreamWidths without widths given); false when
// the kind cannot be split into n_streams.
bool standard_split(ParmKind pk, int size, int n_streams, StreamLayout& L) {
  L.kind = pk;
  const bool energy = has(pk, HASENERGY | HASZEROC);
  if (energy && has(pk, HASNULLE)) ++size;
  if (base_kind(pk) == DISCRETE) {
    L.discrete = true;
    L.widths.assign(size, 1);
    return true;
  }
  const Spans sp = find_spans(pk, size);
  const int ne_tab = num_energy(pk);
  const int ne_obs = ne_tab - (has(pk, HASNULLE) ? 1 : 0);
  const int n_static = sp.s[1] - sp.s[0] + 1;
  std::vector<int>& w = L.widths;
  bool ok = true;
  switch (n_streams) {
    case 1:
      w = {size - (has(pk, HASNULLE) ? 1 : 0)};
      break;
    case 2:
      if (energy) {
        w = {size - ne_tab, ne_obs};
        L.energy_separate = true;
      } else if (!has(pk, HASACCS) && has(pk, HASDELTA)) {
        int d = sp.s[5] - sp.s[4] + 1;
        w = {size - d, d};
      } else {
        ok = false;
      }
      break;
    case 3:
      if (has(pk, HASACCS)) {
        int d = sp.s[5] - sp.s[4] + 1, a = sp.s[7] - sp.s[6] + 1;
        w = {size - d - a - (has(pk, HASNULLE) ? 1 : 0), d, a};
      } else if (has(pk, HASDELTA) && energy) {
        w = {n_static, n_static, ne_obs};
        L.energy_separate = true;
      } else {
        ok = false;
      }
      break;
    case 4:
      if (has(pk, HASACCS) && energy) {
        w = {n_static, n_static, n_static, ne_obs};
        L.energy_separate = true;
      } else {
        ok = false;
      }
      break;
    default:
      ok = false;
  }
  return ok;
}

}  // namespace

StreamLayout stream_widths(ParmKind pk, int size, int n_streams) {
  StreamLayout L;
  if (!standard_split(pk, size, n_streams, L))
    raise(6372, strf("SetStreamWidths: cant split %s into %d streams",
                     kind_to_string(pk).c_str(), n_streams));
  return L;
}

bool energy_stream_separate(ParmKind kind, int vec_size, const std::vector<int>& widths) {
  StreamLayout L;
  if (widths.size() < 2 || !standard_split(kind, vec_size, static_cast<int>(widths.size()), L))
    return false;
  return L.energy_separate && L.widths == widths;
}

void to_stream_order(FrameMatrix& frames, ParmKind kind, const std::vector<int>& widths) {
  const int dim = static_cast<int>(frames.cols());
  if (!energy_stream_separate(kind, dim, widths)) return;
  // The table's blocks (statics, deltas, ...) each end with their energy;
  // with _N the statics' energy is absent from the observations.
  const int n_energy = num_energy(kind);
  const bool null_e = has(kind, HASNULLE);
  const int block = (dim + (null_e ? 1 : 0)) / n_energy;
  std::vector<int> order, energies;
  for (int b = 0, col = 0; b < n_energy; ++b) {
    const int width = (b == 0 && null_e) ? block - 1 : block;
    const int n_plain = block - 1;
    for (int j = 0; j < n_plain; ++j) order.push_back(col + j);
    if (width == block) energies.push_back(col + n_plain);
    col += width;
  }
  order.insert(order.end(), energies.begin(), energies.end());
  std::vector<float> row(dim);
  for (Eigen::Index t = 0; t < frames.rows(); ++t) {
    float* r = frames.row(t).data();
    for (int k = 0; k < dim; ++k) row[k] = r[order[k]];
    std::copy(row.begin(), row.end(), r);
  }
}

void extract_observation(const float* fp, const StreamLayout& L,
                         std::vector<std::vector<float>>& out) {
  const int ns = static_cast<int>(L.widths.size());
  out.resize(ns);
  for (int s = 0; s < ns; ++s) out[s].resize(L.widths[s]);
  const ParmKind pk = L.kind;
  if (L.discrete) {
    for (int s = 0; s < ns; ++s) out[s][0] = fp[s];
    return;
  }
  if (L.energy_separate) {
    const bool want_e = !has(pk, HASNULLE);
    std::vector<float>& ev = out[ns - 1];
    size_t k = 0;
    if (ns == 2) {
      // Statics and energy interleave per block: n-1 values then an energy.
      const int w = L.widths[0] + num_energy(pk), n = w / num_energy(pk);
      size_t j = 0;
      for (int i = 1; i <= w; ++i) {
        if (i % n == 0) {
          if (want_e || i > n) ev[k++] = *fp;
          ++fp;
        } else {
          out[0][j++] = *fp++;
        }
      }
    } else {
      for (int s = 0; s + 1 < ns; ++s) {
        for (int j = 0; j < L.widths[s]; ++j) out[s][j] = *fp++;
        if (want_e || s > 0) ev[k++] = *fp;
        ++fp;
      }
    }
    if (k != ev.size())
      raise(6391, strf("ExtractObservation: %zu of %zu E vals copied", k, ev.size()));
    return;
  }
  const bool skip_e = has(pk, HASENERGY | HASZEROC) && has(pk, HASNULLE);
  int n_static = 0;
  if (skip_e) {
    n_static = L.widths[0];
    if (ns == 1) n_static = (n_static + 1) / num_energy(pk) - 1;
  }
  int k = 0;
  for (int s = 0; s < ns; ++s)
    for (int j = 0; j < L.widths[s]; ++j) {
      out[s][j] = *fp++;
      if (skip_e && ++k == n_static) ++fp;
    }
}

std::string explain_observation(const StreamLayout& L, int items) {
  const ParmKind pk = L.kind;
  const int ns = static_cast<int>(L.widths.size());
  std::string out;
  int n_total = 0;
  for (int w : L.widths) n_total += w;
  if (has(pk, HASNULLE)) ++n_total;
  int n = 1;
  if (has(pk, HASDELTA)) {
    ++n;
    if (has(pk, HASACCS)) {
      ++n;
      if (has(pk, HASTHIRD)) ++n;
    }
  }
  int n_static = n_total / n;
  if (L.energy_separate) --n_static;
  int n_del = n_static * 2;
  if (has(pk, HASNULLE) && !L.energy_separate) {
    --n_del;
    --n_static;
    --n_total;
  }
  bool idd = false;
  if (L.discrete || has(pk, HASVQ)) {
    std::string b = "x:";
    pad(b);
    out += b;
    for (int s = 1; s <= ns; ++s) out += strf(" VQ[%d]=VQindex ", s);
    out += '\n';
    idd = true;
  }
  if (L.discrete) return out;
  const std::string ename = has(pk, HASENERGY) ? "E" : "C0";
  std::string base = kind_to_string(base_kind(pk)).substr(0, 5);
  for (int s = 1; s <= ns; ++s) {
    std::string b;
    if (!idd || ns > 1) b = "x" + (ns > 1 ? strf(".%d", s) : std::string()) + ":";
    pad(b);
    out += b;
    int k = 0;
    std::string name;  // kept across items: HTK reuses it for a 4th energy term
    for (int j = 1; j <= L.widths[s - 1]; ++j) {
      int idx = j;
      if (L.energy_separate && s == ns) {
        switch (has(pk, HASNULLE) ? j + 1 : j) {
          case 1: name = ename; break;
          case 2: name = "Del" + ename; break;
          case 3: name = "Acc" + ename; break;
          default: break;
        }
      } else {
        bool is_e = false;
        if (has(pk, HASENERGY | HASZEROC) && !L.energy_separate) {
          if (s == 1)
            is_e = (!has(pk, HASNULLE) && j == n_static) || j == n_del || j == n_total;
          else
            is_e = j == L.widths[s - 1];
        }
        name.clear();
        switch (s) {
          case 1:
            if (j <= n_static) {
              if (!is_e) name = base;
            } else if (j <= n_del) {
              name = "Del";
              idx -= n_static;
            } else {
              name = "Acc";
              idx -= n_del;
            }
            break;
          case 2: name = "Del"; break;
          case 3: name = "Acc"; break;
          default: break;
        }
        if (is_e) name += ename;
        else name += strf("-%d", idx);
      }
      put_item(out, strf("%8s", name.c_str()).c_str(), k, items, j < L.widths[s - 1]);
    }
    if (k > 0) out += '\n';
  }
  return out;
}

std::string print_observation(long index, const StreamLayout& L,
                              const std::vector<std::vector<float>>& v, int items,
                              const std::vector<int>& vq) {
  const int ns = static_cast<int>(L.widths.size());
  std::string out;
  bool idd = false;
  if (L.discrete || has(L.kind, HASVQ)) {
    std::string b = index >= 0 ? strf("%ld:", index) : std::string();
    pad(b);
    out += b;
    for (int s = 0; s < ns; ++s)
      out += strf(" VQ[%d]=%d ", s + 1, vq.empty() ? int(v[s][0]) : vq[s]);
    out += '\n';
    idd = true;
  }
  if (L.discrete) return out;
  char item[64];
  for (int s = 0; s < ns; ++s) {
    std::string b;
    if (index >= 0 && (!idd || ns > 1))
      b = strf("%ld", index) + (ns > 1 ? strf(".%d", s + 1) : std::string()) + ":";
    pad(b);
    out += b;
    int k = 0;
    const int w = L.widths[s];
    for (int j = 0; j < w; ++j) {
      std::snprintf(item, sizeof item, "%8.3f", v[s][j]);
      put_item(out, item, k, items, j + 1 < w);
    }
    if (k > 0) out += '\n';
  }
  return out;
}

}  // namespace ghtk
