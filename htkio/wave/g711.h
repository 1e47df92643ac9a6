// G.711 mu-law and A-law expansion to 16-bit linear samples, the values
// HWave's tables hold.
#pragma once
#include <cstdint>

namespace ghtk {

int16_t mulaw_to_linear(uint8_t code);
int16_t alaw_to_linear(uint8_t code);

}  // namespace ghtk
