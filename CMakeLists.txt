cmake_minimum_required(VERSION 3.16)
project(GraspHTK VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
# Tests, fuzz replays and benchmarks only when GraspHTK is the top project
# (not as a subproject through add_subdirectory or FetchContent).
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" ghtk_top_level)
option(GHTK_BUILD_TESTS "Build the tests, fuzz replays and benchmarks" ${ghtk_top_level})
if(GHTK_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# Sanitizer builds (./run test-asan, ./run test-tsan): e.g.
# -DGHTK_SANITIZE=address,undefined or -DGHTK_SANITIZE=thread.
set(GHTK_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize= list)")
if(GHTK_SANITIZE)
  # -O1, as the sanitizers advise: a third less build time for CI's run.
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DNDEBUG")
  add_compile_options(-fsanitize=${GHTK_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${GHTK_SANITIZE})
  add_compile_definitions(GHTK_SANITIZED=1)
endif()

# Fuzz targets (fuzz/NAME_fuzz.cpp): with -DGHTK_FUZZ=ON (clang) libFuzzer
# executables for ./run fuzz; otherwise each is a test that replays its
# seeds and fixed mutations of them.
option(GHTK_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(GHTK_FUZZ)
  include(fuzz/fuzzing.cmake)
endif()
find_path(SNDFILE_INCLUDE_DIR sndfile.h REQUIRED)
find_library(SNDFILE_LIBRARY sndfile REQUIRED)

# One static library per room (a folder of one concern), named ghtk_ROOM,
# made of every .cpp of the folder, so adding a module needs no edit here.
# The dependencies listed are the rooms the folder's includes name: the
# arrows of the architecture (README), pointing one way.
# Each is also GraspHTK::ROOM, the name it has in the installed package.
set(GHTK_ROOMS "")
function(ghtk_room name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(ghtk_${name} STATIC ${sources})
  add_library(GraspHTK::${name} ALIAS ghtk_${name})
  set_target_properties(ghtk_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(ghtk_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(ghtk_${name} PUBLIC ${ARGN})
  set(GHTK_ROOMS ${GHTK_ROOMS} ghtk_${name} PARENT_SCOPE)
endfunction()

# htkio: the base, then HTK's file formats.
ghtk_room(base htkio/base Boost::program_options Threads::Threads)
ghtk_room(wave htkio/wave ghtk_base ${SNDFILE_LIBRARY})
target_include_directories(ghtk_wave PRIVATE ${SNDFILE_INCLUDE_DIR})
ghtk_room(coding htkio/coding ghtk_base)
# HTK's float/double rounding is reproduced step by step: no fused
# multiply-adds; -O3 vectorises the loops whose iterations are independent
# (and square roots, once they need not set errno).
target_compile_options(ghtk_coding PRIVATE -ffp-contract=off -fno-math-errno -O3)
# VQ codebooks (HVQ): the tables a _V target quantises with.
ghtk_room(vq htkio/vq ghtk_base)
ghtk_room(parm htkio/parm ghtk_vq ghtk_wave ghtk_coding ghtk_base Eigen3::Eigen)
ghtk_room(labels htkio/labels ghtk_base)
ghtk_room(slf htkio/slf ghtk_base)
ghtk_room(dict htkio/dict ghtk_slf ghtk_base)
# hmmdefs: the model set, its files, training and editing.
ghtk_room(model hmmdefs/model ghtk_parm ghtk_labels ghtk_base)
ghtk_room(mmf hmmdefs/mmf ghtk_model ghtk_base)
ghtk_room(train hmmdefs/train ghtk_model ghtk_parm ghtk_labels ghtk_base)
ghtk_room(edit hmmdefs/edit ghtk_mmf ghtk_model ghtk_parm ghtk_base)
# adaptation: base classes, regression trees, transforms (HERest -u a, HVite -k).
ghtk_room(adapt hmmdefs/adapt ghtk_mmf ghtk_train ghtk_model ghtk_base Eigen3::Eigen)
target_compile_options(ghtk_adapt PRIVATE -ffp-contract=off)
# lattice: word networks, their expansion to models, the decoder.
ghtk_room(wordnet lattice/wordnet ghtk_dict ghtk_slf ghtk_base)
ghtk_room(network lattice/network ghtk_dict ghtk_slf ghtk_base)
ghtk_room(decoder lattice/decoder ghtk_network ghtk_model ghtk_labels ghtk_dict ghtk_slf ghtk_base)
# transcription: scoring (HResults) and editing (HLEd) of label files.
ghtk_room(scoring transcription/scoring ghtk_labels ghtk_base)
ghtk_room(editing transcription/editing ghtk_labels ghtk_dict ghtk_base)
# transcription: label statistics and bigrams (HLStats).
ghtk_room(statistics transcription/statistics ghtk_labels ghtk_base)
# tools: each tool's driver (the loop over files, outputs, threads).
ghtk_room(tools tools ghtk_decoder ghtk_network ghtk_wordnet ghtk_adapt ghtk_train ghtk_edit ghtk_mmf
          ghtk_scoring ghtk_editing ghtk_statistics ghtk_parm ghtk_wave ghtk_coding ghtk_labels ghtk_dict
          ghtk_slf ghtk_base)
# The paper's own pieces: glove simulator, segmentation metrics, report.
ghtk_room(grasp grasp ghtk_labels ghtk_base)

# One executable per bin/NAME.cpp, named NAME (HList, HCopy, ...).
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bin/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE ghtk_tools ghtk_grasp)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  list(APPEND TOOL_TARGETS ${tool})
endforeach()

include(cmake/install.cmake)
# The Python module (when pybind11 and numpy are there).
add_subdirectory(python)
if(NOT GHTK_BUILD_TESTS)
  return()
endif()

# Benchmarks: bench/NAME.cpp, built but never run by the tests.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(b ${src} NAME_WE)
  add_executable(${b} ${src})
  target_link_libraries(${b} PRIVATE ghtk_tools ghtk_grasp)
  set_target_properties(${b} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()

# Tests: tests/ROOM/.../test_NAME.cpp, one executable each, so one module's
# broken test never hides another's. Golden data (HTK 3.4.1's outputs) is
# in tests/golden.
enable_testing()
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/test_*.cpp)
file(GLOB TEST_SUPPORT CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/support/*.cpp)
add_library(testsupport STATIC ${TEST_SUPPORT})
target_link_libraries(testsupport PUBLIC ghtk_tools ghtk_grasp GTest::gtest)
target_compile_definitions(testsupport PUBLIC
  GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden/grasp"
  TOOL_DIR="${PROJECT_BINARY_DIR}/bin"
  BUILD_DIR="${PROJECT_BINARY_DIR}"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(src ${TEST_SOURCES})
  get_filename_component(t ${src} NAME_WE)
  add_executable(${t} ${src})
  target_link_libraries(${t} PRIVATE testsupport GTest::gtest_main)
  if(TOOL_TARGETS)
    add_dependencies(${t} ${TOOL_TARGETS})
  endif()
  gtest_discover_tests(${t} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

add_subdirectory(fuzz)

# The Python module's tests (pytest), against the same golden data; not in
# sanitizer builds, whose module the plain interpreter cannot load.
if(GHTK_PYTHON AND NOT GHTK_SANITIZE)
  add_test(NAME python.pytest
           COMMAND ${GHTK_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${GHTK_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;GOLDEN_DIR=${PROJECT_SOURCE_DIR}/tests/golden/grasp;GHTK_BUILD_DIR=${PROJECT_BINARY_DIR}")
endif()
