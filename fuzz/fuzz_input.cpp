#include "fuzz/fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace ghtk::fuzz {
namespace {

struct TempPath {
  std::string path;
  TempPath() {
    char templ[] = "/tmp/ghtk_fuzz_XXXXXX";
    const int fd = ::mkstemp(templ);
    if (fd < 0) std::abort();
    ::close(fd);
    path = templ;
  }
  ~TempPath() { ::unlink(path.c_str()); }
};

}  // namespace

std::string temp_file_with(const std::string& bytes) {
  static const TempPath temp;
  std::FILE* f = std::fopen(temp.path.c_str(), "wb");
  if (!f) std::abort();
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  return temp.path;
}

}  // namespace ghtk::fuzz
