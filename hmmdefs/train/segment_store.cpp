#include "hmmdefs/train/segment_store.h"

#include <algorithm>

namespace ghtk {

void SegmentStore::add(const float* rows, int frames) {
  data_.insert(data_.end(), rows, rows + size_t(frames) * dim_);
  offset_.push_back(offset_.back() + frames);
}

int SegmentStore::max_length() const {
  int m = 0;
  for (int i = 0; i < count(); ++i) m = std::max(m, length(i));
  return m;
}

int SegmentStore::min_length() const {
  int m = count() ? length(0) : 0;
  for (int i = 1; i < count(); ++i) m = std::min(m, length(i));
  return m;
}

}  // namespace ghtk
