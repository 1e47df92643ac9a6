// The fuzz targets without libFuzzer (any compiler): every input file is
// replayed, then a fixed number of mutations of them (bit flips, bytes
// set, inserted and deleted, chunks repeated and cut, inputs spliced),
// drawn from a fixed seed, so the run is the same each time. The test
// suite runs each target this way; `./run fuzz` runs the real fuzzer.
//
//   NAME_replay [--mutations N] [--save K FILE] FILE_OR_DIR ...
//
// --save K FILE writes mutation K (0-based) to FILE instead of running it,
// to turn a failing run into a regression input.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

std::vector<std::string> inputs_of(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  auto add = [&](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    out.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  for (const std::string& p : paths) {
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) add(f);
    } else if (std::filesystem::exists(p)) {
      add(p);
    }
  }
  return out;
}

struct Rng {
  uint64_t s = 0x9E3779B97F4A7C15ull;
  uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  size_t below(size_t n) { return n ? static_cast<size_t>(next() % n) : 0; }
};

void mutate(std::string& x, const std::vector<std::string>& pool, Rng& r) {
  static const unsigned char kSpecial[] = {0, 1, 0x7f, 0x80, 0xff, '\n', ' ', '"', '\\', '-', '.',
                                           '9', '<', '>', '=', '{', '}', '(', ')', '[', ']', '~'};
  switch (r.below(7)) {
    case 0:
      if (!x.empty()) x[r.below(x.size())] ^= static_cast<char>(1u << r.below(8));
      break;
    case 1:
      if (!x.empty()) x[r.below(x.size())] = static_cast<char>(kSpecial[r.below(sizeof kSpecial)]);
      break;
    case 2: x.insert(r.below(x.size() + 1), 1, static_cast<char>(kSpecial[r.below(sizeof kSpecial)])); break;
    case 3:
      if (!x.empty()) x.erase(r.below(x.size()), 1 + r.below(8));
      break;
    case 4:
      if (!x.empty()) {
        const size_t at = r.below(x.size()), n = 1 + r.below(std::min<size_t>(64, x.size() - at));
        x.insert(at, x.substr(at, n));
      }
      break;
    case 5: x.resize(r.below(x.size() + 1)); break;
    default: {
      const std::string& other = pool[r.below(pool.size())];
      const size_t cut = r.below(x.size() + 1), from = r.below(other.size() + 1);
      x = x.substr(0, cut) + other.substr(from);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  long mutations = 0, save = -1;
  std::string save_file;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--mutations") && i + 1 < argc) {
      mutations = std::atol(argv[++i]);
    } else if (!std::strcmp(argv[i], "--save") && i + 2 < argc) {
      save = std::atol(argv[++i]);
      save_file = argv[++i];
    } else {
      paths.push_back(argv[i]);
    }
  }
  const std::vector<std::string> inputs = inputs_of(paths);
  if (inputs.empty()) {
    std::fprintf(stderr, "no inputs\n");
    return 2;
  }
  if (save < 0)
    for (const std::string& in : inputs)
      LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(in.data()), in.size());
  Rng r;
  for (long i = 0; i < std::max(mutations, save + 1); ++i) {
    std::string x = inputs[r.below(inputs.size())];
    for (size_t k = 0, n = 1 + r.below(4); k < n; ++k) mutate(x, inputs, r);
    if (i == save) {
      std::ofstream(save_file, std::ios::binary) << x;
      return 0;
    }
    if (save < 0) LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(x.data()), x.size());
  }
  std::printf("%zu inputs and %ld mutations: no finding\n", inputs.size(), mutations);
  return 0;
}
