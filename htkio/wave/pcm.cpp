#include "htkio/wave/pcm.h"

#include "htkio/base/byte_order.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

std::string_view load_bytes(std::string_view bytes, size_t offset, size_t count,
                            const std::string& name) {
  if (offset > bytes.size())
    raise(6250, strf("ConsumeHeader: header of %zu bytes but File %s has %zu", offset,
                     name.c_str(), bytes.size()));
  const size_t have = bytes.size() - offset;
  if (have < count)
    raise(6253, strf("LoadData: File %s holds %zu data bytes, its header gives %zu", name.c_str(),
                     have, count));
  return bytes.substr(offset, count);
}

std::vector<int16_t> load_pcm16(std::string_view bytes, size_t offset, size_t count,
                                bool little_endian, const std::string& name) {
  const auto* p = reinterpret_cast<const unsigned char*>(
      load_bytes(bytes, offset, 2 * count, name).data());
  std::vector<int16_t> out(count);
  for (size_t i = 0; i < count; ++i)
    out[i] = static_cast<int16_t>(bytes::get16(p + 2 * i, !little_endian));
  return out;
}

}  // namespace ghtk
