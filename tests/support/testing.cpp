#include "tests/support/testing.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ghtk::test {

std::string golden(const std::string& rel) { return std::string(GOLDEN_DIR) + "/" + rel; }
std::string tool(const std::string& name) { return name; }
std::string tool_dir() { return TOOL_DIR; }

std::string memory_limit() {
#ifdef GHTK_SANITIZED
  return "";
#else
  return "ulimit -v 300000; ";
#endif
}
std::string source(const std::string& rel) { return std::string(SOURCE_DIR) + "/" + rel; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const std::string& path, const std::string& data) {
  std::ofstream out(path, std::ios::binary);
  out << data;
}

std::string without_date(const std::string& text) {
  auto at = text.find("  Date:");
  return at == std::string::npos ? text : text.substr(0, at) + text.substr(text.find('\n', at) + 1);
}

RunResult run(const std::string& command, const std::string& cwd) {
  TempDir capture;
  std::string out = capture / "out", err = capture / "err";
  std::string cmd = "PATH='" + tool_dir() + "':\"$PATH\"; " +
                    (cwd.empty() ? "" : "cd '" + cwd + "' && ") + "( " + command + " ) >'" + out +
                    "' 2>'" + err + "' </dev/null";
  int st = std::system(cmd.c_str());
  RunResult r;
  if (WIFEXITED(st)) r.status = WEXITSTATUS(st);
  else if (WIFSIGNALED(st)) r.status = 128 + WTERMSIG(st);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

TempDir::TempDir() {
  std::string templ = (std::filesystem::temp_directory_path() / "ghtk_test_XXXXXX").string();
  if (!::mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
  path_ = templ;
}

TempDir::~TempDir() {
  if (!std::getenv("GHTK_KEEP_TMP")) {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
}

std::string golden_models_with_sp() {
  std::string mmf = slurp(golden("htk/hmm10/hmmdefs"));
  std::string sil = mmf.substr(mmf.find("~h \"SIL\""));
  std::string st = sil.substr(sil.find("<STATE> 3"), sil.find("<STATE> 4") - sil.find("<STATE> 3"));
  st.replace(0, 9, "<STATE> 2");
  return mmf + "~h \"sp\"\n<BEGINHMM>\n<NUMSTATES> 3\n" + st +
         "<TRANSP> 3\n 0 0.7 0.3\n 0 0.6 0.4\n 0 0 0\n<ENDHMM>\n";
}

void write_damaged_parm_files(const TempDir& d) {
  const std::string src = slurp(golden("corpus/data/u1_train_005.usr"));
  spit(d / "trunc.usr", src.substr(0, 10));
  spit(d / "short.usr", src.substr(0, 500));
  std::string crc = slurp(golden("formats/hcopy/u1_train_005.crc.usr"));
  crc[40] ^= 2;
  spit(d / "crc.usr", crc);
  std::string kind = src;
  kind[11] = 20;
  spit(d / "kind.usr", kind);
}

}  // namespace ghtk::test
