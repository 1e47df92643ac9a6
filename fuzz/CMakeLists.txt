# One libFuzzer executable per fuzz/NAME_fuzz.cpp (GHTK_FUZZ=ON only).
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
foreach(src ${FUZZ_SOURCES})
  get_filename_component(f ${src} NAME_WE)
  add_executable(${f} ${src})
  target_link_libraries(${f} PRIVATE ghtk_wave)
  target_link_options(${f} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${f} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
