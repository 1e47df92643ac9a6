// Storage that never moves for blocks of elements taken and given back
// often (the token sets of active decoder instances): blocks are carved
// from large chunks and recycled by size, so memory follows what is in
// use, not the size of the network.
#pragma once
#include <algorithm>
#include <map>
#include <memory>
#include <vector>

namespace ghtk {

template <class T>
class BlockPool {
 public:
  T* take(size_t n) {
    auto f = free_.find(n);
    if (f != free_.end() && !f->second.empty()) {
      T* p = f->second.back();
      f->second.pop_back();
      return p;
    }
    while (current_ < chunks_.size() && used_ + n > chunks_[current_].size) {
      ++current_;
      used_ = 0;
    }
    if (current_ == chunks_.size()) {
      const size_t size = std::max(kChunk, n);
      chunks_.push_back(Chunk{std::make_unique<T[]>(size), size});
    }
    T* p = chunks_[current_].data.get() + used_;
    used_ += n;
    return p;
  }
  void give(T* p, size_t n) { free_[n].push_back(p); }
  // Every block back at once; the chunks are kept for reuse.
  void clear() {
    free_.clear();
    current_ = used_ = 0;
  }

 private:
  static constexpr size_t kChunk = 1 << 14;
  struct Chunk {
    std::unique_ptr<T[]> data;
    size_t size;
  };
  std::vector<Chunk> chunks_;
  size_t current_ = 0, used_ = 0;
  std::map<size_t, std::vector<T*>> free_;
};

}  // namespace ghtk
