// Whole-file reading and safe writing: outputs go to a temporary name and
// are renamed into place only when complete, so a failed tool never leaves
// a partial file behind.
#pragma once
#include <cstdio>
#include <string>

namespace ghtk {

// Reads a whole file. Throws HtkError(code, "Function: Cannot open ...").
std::string read_file(const std::string& path, int code = 5010, const char* function = "ReadFile",
                      const char* what = "Cannot open file");
// Reads a whole text source (a dictionary, an HMM list, an MMF, an edit
// script) as HTK's InitSource does: a file that cannot be opened raises
// HTK's two frames, "InitSource: Cannot open source file <path>" (5010) and
// "<failure> <path>" (code), e.g. failure "ReadDict: Can't open file".
std::string read_source_file(const std::string& path, int code, const char* failure);
bool file_exists(const std::string& path);

// An output file written under "<path>.tmpXXXXXX", flushed to disk and
// renamed to path on commit(). Destroyed without commit(), or when the
// process is stopped by SIGTERM/SIGINT/SIGHUP, it removes the temporary. A
// path that is a symbolic link is written through to the file it names; a
// FIFO or a device (/dev/null) is written directly, as HTK writes it.
class AtomicFile {
 public:
  // A file that cannot be created raises code with "<failure> <path> (<reason>)";
  // failure is HTK's text for the file, e.g. "SaveBuffer: cannot create file".
  AtomicFile(const std::string& path, int code = 5010,
             const char* failure = "OpenOutput: Cannot create output file");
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
void write_file_atomic(const std::string& path, const std::string& data, int code = 5010,
                       const char* failure = "OpenOutput: Cannot create output file");

}  // namespace ghtk
