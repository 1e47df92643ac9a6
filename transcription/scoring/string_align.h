// HResults' dynamic-programming string alignment of a recognised label
// sequence (test, along i) against its reference (along j), with HTK's
// penalties and tie-breaking: substitution 10, deletion 7, insertion 7,
// preferring hit/substitution, then insertion, then deletion; or NIST's
// 4/3/3 preferring deletion, then hit/substitution, then insertion. Labels
// of the null class are aligned for free and never counted.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghtk {

struct AlignCounts {
  int hit = 0, del = 0, sub = 0, ins = 0;
  int errors() const { return del + sub + ins; }
};

enum class AlignDir : uint8_t { Diag, Vert, Hor, Nil };

// One step of the best path: Diag pairs ref[ref_index] with
// test[test_index]; Vert is a reference label alone (deletion or a null
// reference), Hor a test label alone (insertion or a null test label).
struct AlignStep {
  AlignDir dir;
  int ref_index;   // -1 for Hor
  int test_index;  // -1 for Vert
};

class Alignment {
 public:
  // Symbols are label ids; null_id is the null class ("???" unless -z).
  Alignment(const std::vector<int>& ref, const std::vector<int>& test, int null_id, bool nist);
  // Counts along the best path to the end of both sequences.
  const AlignCounts& counts() const { return grid_.back(); }
  // The best path, from the start of both sequences.
  std::vector<AlignStep> path() const;

 private:
  struct Cell : AlignCounts {
    int score = 0;
    AlignDir dir = AlignDir::Nil;
  };
  Cell& at(int i, int j) { return grid_[static_cast<size_t>(i) * (n_ref_ + 1) + j]; }
  const Cell& at(int i, int j) const { return grid_[static_cast<size_t>(i) * (n_ref_ + 1) + j]; }

  int n_ref_, n_test_;
  std::vector<Cell> grid_;  // (n_test+1) x (n_ref+1), row i = test prefix
};

}  // namespace ghtk
