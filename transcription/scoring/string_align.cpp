#include "transcription/scoring/string_align.h"

namespace ghtk {

namespace {

struct Penalties {
  int sub, del, ins;
};
constexpr Penalties kHtk{10, 7, 7};
constexpr Penalties kNist{4, 3, 3};

// The move chosen among insertion (h), diagonal (d) and deletion (v)
// scores, with each procedure's order of preference on ties.
AlignDir pick(int h, int d, int v, bool nist) {
  if (nist) {
    if (v <= d && v <= h) return AlignDir::Vert;
    return d <= h ? AlignDir::Diag : AlignDir::Hor;
  }
  if (d <= h && d <= v) return AlignDir::Diag;
  return h < v ? AlignDir::Hor : AlignDir::Vert;
}

}  // namespace

Alignment::Alignment(const std::vector<int>& ref, const std::vector<int>& test, int null_id,
                     bool nist)
    : n_ref_(static_cast<int>(ref.size())), n_test_(static_cast<int>(test.size())),
      grid_(static_cast<size_t>(n_test_ + 1) * (n_ref_ + 1)) {
  const Penalties pen = nist ? kNist : kHtk;
  for (int i = 1; i <= n_test_; ++i) {
    Cell& c = at(i, 0);
    c = at(i - 1, 0);
    c.dir = AlignDir::Hor;
    if (test[i - 1] != null_id) {
      c.score += pen.ins;
      ++c.ins;
    }
  }
  for (int j = 1; j <= n_ref_; ++j) {
    Cell& c = at(0, j);
    c = at(0, j - 1);
    c.dir = AlignDir::Vert;
    if (ref[j - 1] != null_id) {
      c.score += pen.del;
      ++c.del;
    }
  }
  for (int i = 1; i <= n_test_; ++i) {
    bool test_null = test[i - 1] == null_id;
    for (int j = 1; j <= n_ref_; ++j) {
      bool ref_null = ref[j - 1] == null_id;
      Cell& c = at(i, j);
      const Cell& left = at(i - 1, j);   // insertion predecessor
      const Cell& diag = at(i - 1, j - 1);
      const Cell& down = at(i, j - 1);   // deletion predecessor
      if (ref_null && test_null) {
        AlignDir dir = pick(left.score, diag.score, down.score, nist);
        c = dir == AlignDir::Diag ? diag : dir == AlignDir::Hor ? left : down;
        c.dir = dir;
      } else if (ref_null) {
        c = down;
        c.dir = AlignDir::Vert;
      } else if (test_null) {
        c = left;
        c.dir = AlignDir::Hor;
      } else {
        bool same = ref[j - 1] == test[i - 1];
        int h = left.score + pen.ins;
        int d = diag.score + (same ? 0 : pen.sub);
        int v = down.score + pen.del;
        AlignDir dir = pick(h, d, v, nist);
        if (dir == AlignDir::Diag) {
          c = diag;
          c.score = d;
          ++(same ? c.hit : c.sub);
        } else if (dir == AlignDir::Hor) {
          c = left;
          c.score = h;
          ++c.ins;
        } else {
          c = down;
          c.score = v;
          ++c.del;
        }
        c.dir = dir;
      }
    }
  }
  grid_[0].dir = AlignDir::Nil;
}

std::vector<AlignStep> Alignment::path() const {
  std::vector<AlignStep> steps;
  int i = n_test_, j = n_ref_;
  while (true) {
    AlignDir dir = at(i, j).dir;
    if (dir == AlignDir::Nil) break;
    switch (dir) {
      case AlignDir::Diag: steps.push_back({dir, --j, --i}); break;
      case AlignDir::Vert: steps.push_back({dir, --j, -1}); break;
      case AlignDir::Hor: steps.push_back({dir, -1, --i}); break;
      case AlignDir::Nil: break;
    }
  }
  return {steps.rbegin(), steps.rend()};
}

}  // namespace ghtk
