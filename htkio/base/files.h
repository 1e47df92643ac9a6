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

// An output file written under "<path>.tmpXXXXXX" and renamed to path on
// commit(). Destroyed without commit(), it removes the temporary.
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
  std::string path_, tmp_;
  std::FILE* fp_ = nullptr;
  int code_;
};

// Writes text to path atomically.
void write_file_atomic(const std::string& path, const std::string& data, int code = 5010);

}  // namespace ghtk
