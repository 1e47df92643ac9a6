// Byte-order helpers for HTK binary files.
#pragma once
#include <cstdint>
#include <cstring>

namespace ghtk::bytes {

inline bool host_is_big_endian() {
  const uint16_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 0;
}

inline uint16_t get16(const unsigned char* p, bool big) {
  return big ? uint16_t(p[0] << 8 | p[1]) : uint16_t(p[1] << 8 | p[0]);
}
inline uint32_t get32(const unsigned char* p, bool big) {
  return big ? uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]
             : uint32_t(p[3]) << 24 | uint32_t(p[2]) << 16 | uint32_t(p[1]) << 8 | p[0];
}
inline float get_float(const unsigned char* p, bool big) {
  uint32_t u = get32(p, big);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
inline void put16(unsigned char* p, uint16_t v, bool big) {
  if (big) { p[0] = v >> 8; p[1] = v & 0xff; }
  else { p[1] = v >> 8; p[0] = v & 0xff; }
}
inline void put32(unsigned char* p, uint32_t v, bool big) {
  for (int i = 0; i < 4; ++i) p[big ? 3 - i : i] = (v >> (8 * i)) & 0xff;
}
inline void put_float(unsigned char* p, float f, bool big) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  put32(p, u, big);
}

}  // namespace ghtk::bytes
