// Whole-file reading and safe writing: outputs go to a temporary name and
// are renamed into place only when complete, so a failed tool never leaves
// a partial file behind.
#pragma once
#include <cstdio>
#include <string>

namespace ghtk {

// Reads a whole file. Throws HtkError(code, "Function: Cannot open ...").
std::string read_file(const std::string& path, int code = 5010,
                      const char* function = "ReadFile");
bool file_exists(const std::string& path);

// An output file written under "<path>.tmpXXXXXX", flushed to disk and
// renamed to path on commit(). Destroyed without commit(), or when the
// process is stopped by SIGTERM/SIGINT/SIGHUP, it removes the temporary. A
// path that is a symbolic link is written through to the file it names; a
// FIFO or a device (/dev/null) is written directly, as HTK writes it.
class AtomicFile {
 public:
  AtomicFile(const std::string& path, int code = 5010, const char* function = "OpenOutput");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() { return fp_; }
  void write(const void* data, size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, target_, tmp_;  // tmp_ "" when writing directly
  std::FILE* fp_ = nullptr;
  int code_;
  int cleanup_slot_ = -1;
};

// Writes text to path atomically.
void write_file_atomic(const std::string& path, const std::string& data, int code = 5010);

}  // namespace ghtk
