// A bounds-checked cursor over a file's bytes for the header parsers:
// reading past the end is HWave's 6250 "unexpected end of file" error.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "htkio/base/byte_order.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

class ByteReader {
 public:
  ByteReader(std::string_view bytes, const std::string& name, const char* function)
      : bytes_(bytes), name_(name), function_(function) {}

  size_t pos() const { return pos_; }
  size_t size() const { return bytes_.size(); }
  size_t left() const { return bytes_.size() - pos_; }
  bool at_end() const { return pos_ >= bytes_.size(); }

  const unsigned char* take(size_t n) {
    need(n);
    const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_;
    pos_ += n;
    return p;
  }
  std::string_view text(size_t n) {
    const auto* p = take(n);
    return std::string_view(reinterpret_cast<const char*>(p), n);
  }
  int peek() const {
    need(1);
    return static_cast<unsigned char>(bytes_[pos_]);
  }
  uint16_t u16(bool big) { return bytes::get16(take(2), big); }
  uint32_t u32(bool big) { return bytes::get32(take(4), big); }
  void skip(size_t n) { take(n); }
  void seek(size_t p) {
    if (p > bytes_.size()) fail(p - bytes_.size());
    pos_ = p;
  }

 private:
  void need(size_t n) const {
    if (n > left()) fail(n - left());
  }
  [[noreturn]] void fail(size_t missing) const {
    raise(6250, strf("%s: unexpected end of file %s (%zu bytes short)", function_,
                     name_.c_str(), missing));
  }

  std::string_view bytes_;
  const std::string& name_;
  const char* function_;
  size_t pos_ = 0;
};

}  // namespace ghtk
