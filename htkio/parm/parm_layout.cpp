#include "htkio/parm/parm_layout.h"

#include <algorithm>

namespace ghtk {

// HTK's FindSpans: positions of statics, c0, energy, deltas, accs, thirds in
// a vector of `size` components of kind k (-1 where absent).
Spans find_spans(ParmKind k, int size) {
  Spans sp;
  std::fill(sp.s, sp.s + 10, -1);
  int en = 0, del = 0, acc = 0, c0 = 0, third = 0;
  if (has(k, HASTHIRD))
    third = acc = del = size / 4;
  else if (has(k, HASACCS))
    acc = del = size / 3;
  else if (has(k, HASDELTA))
    del = size / 2;
  if (has(k, HASENERGY)) ++en;
  if (has(k, HASZEROC)) ++c0;
  int stat = size - c0 - en - del - acc - third;
  if (stat > 0) { sp.s[0] = 0; sp.s[1] = stat - 1; }
  if (c0 > 0) sp.s[2] = stat;
  if (en > 0) sp.s[3] = stat + c0;
  if (del > 0) { sp.s[4] = stat + c0 + en; sp.s[5] = stat + c0 + en + del - 1; }
  if (acc > 0) { sp.s[6] = stat + c0 + en + del; sp.s[7] = stat + c0 + en + del + acc - 1; }
  if (third > 0) { sp.s[8] = stat + c0 + en + del + acc; sp.s[9] = sp.s[8] + third - 1; }
  return sp;
}

int total_comps(int n_static, ParmKind k) {
  int n = n_static + has(k, HASENERGY) + has(k, HASZEROC);
  int x = n;
  if (has(k, HASDELTA)) {
    n += x;
    if (has(k, HASACCS)) {
      n += x;
      if (has(k, HASTHIRD)) n += x;
    }
  }
  return n;
}

int num_energy(ParmKind k) {
  if (!has(k, HASENERGY | HASZEROC)) return 0;
  int e = 1;
  if (has(k, HASDELTA)) {
    ++e;
    if (has(k, HASACCS)) {
      ++e;
      if (has(k, HASTHIRD)) ++e;
    }
  }
  return e;
}

}  // namespace ghtk
