// Where library code sends warnings and trace output. Tools own one and
// decide where it goes; libraries never write to stdout directly.
#pragma once
#include <cstdio>
#include <string>

namespace ghtk {

class ProgressLine;

class Reporter {
 public:
  explicit Reporter(std::string tool, std::FILE* out = stdout, int trace = 0)
      : tool_(std::move(tool)), out_(out), trace_(trace) {}
  // Output appended to *sink instead: what one file of a threaded loop
  // prints, kept until its turn comes.
  Reporter(std::string tool, std::string* sink, int trace)
      : tool_(std::move(tool)), out_(nullptr), sink_(sink), trace_(trace) {}

  const std::string& tool() const { return tool_; }
  int trace() const { return trace_; }
  bool tracing(int flag) const { return (trace_ & flag) != 0; }
  void set_trace(int t) { trace_ = t; }

  // " WARNING [-code]  text in TOOL" on the output stream, as HTK prints.
  void warning(int code, const std::string& text);
  // That line, for output collected before it is printed.
  std::string warning_line(int code, const std::string& text) const;
  // Plain text to the output stream (trace lines, summaries).
  void print(const std::string& text);
  void printf(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
  void flush() {
    if (out_) std::fflush(out_);
  }
  int warnings() const { return warnings_; }
  // A progress line on the terminal, cleared before this prints (null: none).
  void set_progress(ProgressLine* p) { progress_ = p; }

 private:
  std::string tool_;
  std::FILE* out_;
  std::string* sink_ = nullptr;
  int trace_;
  int warnings_ = 0;
  ProgressLine* progress_ = nullptr;
};

}  // namespace ghtk
