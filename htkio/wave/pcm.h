// Loading linear PCM sample data that follows a header.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ghtk {

// `count` 16-bit samples at `offset` in `bytes`, in the given byte order.
// Fewer bytes than that is HWave's 6253 (LoadData) error naming the file,
// an offset beyond the file its 6250 (ConsumeHeader).
std::vector<int16_t> load_pcm16(std::string_view bytes, size_t offset, size_t count,
                                bool little_endian, const std::string& name);
// `count` bytes at `offset`, fewer is the same 6253 error.
std::string_view load_bytes(std::string_view bytes, size_t offset, size_t count,
                            const std::string& name);

}  // namespace ghtk
