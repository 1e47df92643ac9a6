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
#include "htkio/base/temp_cleanup.h"

namespace ghtk {

std::string read_file(const std::string& path, int code, const char* function, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) raise(code, strf("%s: %s %s", function, what, path.c_str()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string read_source_file(const std::string& path, int code, const char* failure) {
  return with_frame(code, strf("%s %s", failure, path.c_str()),
                    [&] { return read_file(path, 5010, "InitSource", "Cannot open source file"); });
}

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

namespace {

// Where writing `path` really goes: through symbolic links (as fopen does)
// to the file they name.
std::string resolve_links(std::string path) {
  for (int depth = 0; depth < 40; ++depth) {
    struct stat st;
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
    char buf[4096];
    const ssize_t n = ::readlink(path.c_str(), buf, sizeof buf - 1);
    if (n < 0) return path;
    std::string target(buf, static_cast<size_t>(n));
    if (target.empty() || target[0] != '/') {
      const size_t slash = path.rfind('/');
      if (slash != std::string::npos) target = path.substr(0, slash + 1) + target;
    }
    path = target;
  }
  return path;
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path, int code, const char* failure)
    : path_(path), code_(code) {
  target_ = resolve_links(path);
  struct stat st;
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) {
    // A FIFO, a device (/dev/null, /dev/stdout) or a socket is written
    // directly, as HTK writes it; there is nothing to replace.
    fp_ = std::fopen(target_.c_str(), "wb");
    if (!fp_)
      raise(code, strf("%s %s (%s)", failure, path.c_str(), std::strerror(errno)));
    return;
  }
  std::string templ = target_ + ".tmpXXXXXX";
  int fd = ::mkstemp(templ.data());
  if (fd < 0)
    raise(code, strf("%s %s (%s)", failure, path.c_str(), std::strerror(errno)));
  tmp_ = templ;
  cleanup_slot_ = register_temp(tmp_);
  // mkstemp makes the file 0600: give it the mode the file has, or the
  // usual one for a new file.
  mode_t mode;
  if (exists) {
    mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd, mode);
  fp_ = ::fdopen(fd, "wb");
}

AtomicFile::~AtomicFile() {
  if (!fp_) return;
  std::fclose(fp_);
  if (!tmp_.empty()) {
    ::unlink(tmp_.c_str());
    unregister_temp(cleanup_slot_);
  }
}

void AtomicFile::write(const void* data, size_t n) {
  if (n && std::fwrite(data, 1, n, fp_) != n)
    raise(code_, strf("WriteFile: Cannot write to %s", path_.c_str()));
}

void AtomicFile::commit() {
  if (!fp_) return;
  bool ok = std::fflush(fp_) == 0;
  // The data reach the disk before the name points at them.
  if (!tmp_.empty()) ok = ::fsync(::fileno(fp_)) == 0 && ok;
  ok = std::fclose(fp_) == 0 && ok;
  fp_ = nullptr;
  if (tmp_.empty()) {
    if (!ok) raise(code_, strf("WriteFile: Cannot write %s", path_.c_str()));
    return;
  }
  const bool renamed = ok && std::rename(tmp_.c_str(), target_.c_str()) == 0;
  if (!renamed) ::unlink(tmp_.c_str());
  unregister_temp(cleanup_slot_);
  if (!renamed) raise(code_, strf("WriteFile: Cannot write %s", path_.c_str()));
}

void write_file_atomic(const std::string& path, const std::string& data, int code,
                       const char* failure) {
  AtomicFile f(path, code, failure);
  f.write(data);
  f.commit();
}

}  // namespace ghtk
