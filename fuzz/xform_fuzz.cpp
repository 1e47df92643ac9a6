// Fuzz target: adaptation transform files (~a, with ~b and ~r macros),
// text or binary, read against the tutorial monophones of
// tests/golden/adapt and written again.
#include <filesystem>
#include <fstream>

#include "fuzz/fuzz_input.h"
#include "hmmdefs/adapt/adapt_library.h"
#include "hmmdefs/adapt/adapt_writer.h"
#include "hmmdefs/mmf/mmf.h"

namespace {

std::string adapt_file(const std::string& rel) {
  return std::string(GHTK_SOURCE_DIR) + "/tests/golden/adapt/in/" + rel;
}

ghtk::HmmSet& models() {
  static ghtk::HmmSet hs = ghtk::load_hmm_set(
      {adapt_file("hmm7b/macros"), adapt_file("hmm7b/hmmdefs")}, adapt_file("monophones1"),
      ghtk::MmfConfig{});
  return hs;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ghtk::fuzz::text_of(data, size);
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::AdaptLibrary lib(models(), [&](const std::string& n) -> std::optional<ghtk::MacroFile> {
      if (n == "x") return ghtk::MacroFile{"x", text};
      const std::string f = adapt_file("classes/" + n);
      std::ifstream in(f);
      std::error_code ec;
      if (!std::filesystem::is_regular_file(f, ec) || !in) return std::nullopt;
      return ghtk::MacroFile{f, std::string(std::istreambuf_iterator<char>(in), {})};
    });
    const ghtk::AdaptXFormPtr x = lib.xform("x");
    ghtk::format_adapt_xform(*x, size & 1);
  });
  return 0;
}
