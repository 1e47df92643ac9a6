#include "htkio/base/files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

std::string read_file(const std::string& path, int code, const char* function) {
  std::ifstream in(path, std::ios::binary);
  if (!in) raise(code, strf("%s: Cannot open file %s", function, path.c_str()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

AtomicFile::AtomicFile(const std::string& path, int code, const char* function)
    : path_(path), code_(code) {
  std::string templ = path + ".tmpXXXXXX";
  int fd = ::mkstemp(templ.data());
  if (fd < 0)
    raise(code, strf("%s: Cannot create output file %s (%s)", function, path.c_str(),
                     std::strerror(errno)));
  // mkstemp makes the file 0600; give it the usual permissions.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  tmp_ = templ;
  fp_ = ::fdopen(fd, "wb");
}

AtomicFile::~AtomicFile() {
  if (fp_) {
    std::fclose(fp_);
    ::unlink(tmp_.c_str());
  }
}

void AtomicFile::write(const void* data, size_t n) {
  if (n && std::fwrite(data, 1, n, fp_) != n)
    raise(code_, strf("WriteFile: Cannot write to %s", path_.c_str()));
}

void AtomicFile::commit() {
  if (!fp_) return;
  bool ok = std::fflush(fp_) == 0;
  ok = std::fclose(fp_) == 0 && ok;
  fp_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    ::unlink(tmp_.c_str());
    raise(code_, strf("WriteFile: Cannot write %s", path_.c_str()));
  }
}

void write_file_atomic(const std::string& path, const std::string& data, int code) {
  AtomicFile f(path, code);
  f.write(data);
  f.commit();
}

}  // namespace ghtk
