# One target per fuzz/NAME_fuzz.cpp, its seeds listed in fuzz/seeds/NAME.txt
# (files, globs or folders, relative to the repository), its findings kept
# in fuzz/regressions/NAME/. GHTK_FUZZ=ON: a libFuzzer executable
# (build-fuzz/fuzz/NAME_fuzz). Otherwise: NAME_fuzz_replay, run as the
# test fuzz.NAME over the seeds, the regressions and 20000 mutations
# (2000 for targets whose every input is a whole model set; a tenth of
# that in sanitizer builds, where ./run test replays them under ASan and
# UBSan after the main suite).
set(fuzz_mutations_accumulator 2000)
set(fuzz_mutations_hhed_script 2000)
set(fuzz_mutations_xform 2000)
add_library(fuzzsupport STATIC fuzz_input.cpp fuzz_models.cpp)
target_link_libraries(fuzzsupport PUBLIC ghtk_tools)
target_compile_definitions(fuzzsupport PUBLIC GHTK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(fuzzers)
add_custom_target(fuzz_replays)
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
foreach(src ${FUZZ_SOURCES})
  get_filename_component(f ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${f})
  if(GHTK_FUZZ)
    add_executable(${f} ${src})
    target_link_libraries(${f} PRIVATE fuzzsupport)
    target_link_options(${f} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers ${f})
    set_target_properties(${f} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  else()
    add_executable(${f}_replay ${src} replay_main.cpp)
    add_dependencies(fuzz_replays ${f}_replay)
    target_link_libraries(${f}_replay PRIVATE fuzzsupport)
    set_target_properties(${f}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    set(inputs "")
    file(STRINGS ${PROJECT_SOURCE_DIR}/fuzz/seeds/${name}.txt patterns)
    foreach(p ${patterns})
      file(GLOB found ${PROJECT_SOURCE_DIR}/${p})
      list(APPEND inputs ${found})
    endforeach()
    list(APPEND inputs ${PROJECT_SOURCE_DIR}/fuzz/regressions/${name})
    set(mutations 20000)
    if(DEFINED fuzz_mutations_${name})
      set(mutations ${fuzz_mutations_${name}})
    endif()
    if(GHTK_SANITIZE)  # ten times slower per input: a tenth of the mutations
      math(EXPR mutations "${mutations} / 10")
    endif()
    add_test(NAME fuzz.${name} COMMAND ${f}_replay --mutations ${mutations} ${inputs})
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endif()
endforeach()
