# libFuzzer instrumentation for every library, when the compiler has it
# (clang with libclang-rt): cmake -S . -B build-fuzz -DGHTK_FUZZ=ON
# -DCMAKE_CXX_COMPILER=clang++. Included before the rooms are declared.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }
]] GHTK_HAS_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT GHTK_HAS_LIBFUZZER)
  message(FATAL_ERROR "GHTK_FUZZ=ON needs a compiler with -fsanitize=fuzzer (clang++, libclang-rt-14-dev)")
endif()
add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -g)
add_link_options(-fsanitize=address,undefined)
