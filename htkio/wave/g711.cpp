#include "htkio/wave/g711.h"

namespace ghtk {

int16_t mulaw_to_linear(uint8_t code) {
  const int u = ~code & 0xff;
  const int exponent = (u >> 4) & 7, mantissa = u & 0x0f;
  const int magnitude = (((mantissa << 3) + 0x84) << exponent) - 0x84;
  return static_cast<int16_t>((u & 0x80) ? -magnitude : magnitude);
}

int16_t alaw_to_linear(uint8_t code) {
  const int a = code ^ 0x55;
  int t = (a & 0x0f) << 4;
  const int segment = (a & 0x70) >> 4;
  if (segment == 0)
    t += 8;
  else
    t = (t + 0x108) << (segment - 1);
  return static_cast<int16_t>((a & 0x80) ? t : -t);
}

}  // namespace ghtk
