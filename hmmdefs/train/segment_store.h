// The training segments of one model (the frames of each labelled
// occurrence, or of whole files), held in memory for the segment trainers.
#pragma once
#include <cstddef>
#include <vector>

namespace ghtk {

// Stored segments, frames packed row after row.
class SegmentStore {
 public:
  explicit SegmentStore(int dim = 0) : dim_(dim) { offset_.push_back(0); }
  int dim() const { return dim_; }
  int count() const { return static_cast<int>(offset_.size()) - 1; }
  int length(int i) const { return offset_[i + 1] - offset_[i]; }
  int max_length() const;
  int min_length() const;
  // Frame t (0-based) of segment i (0-based).
  const float* frame(int i, int t) const { return &data_[size_t(offset_[i] + t) * dim_]; }
  void add(const float* rows, int frames);

 private:
  int dim_;
  std::vector<float> data_;
  std::vector<int> offset_;
};

}  // namespace ghtk
