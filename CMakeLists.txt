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
find_package(GTest REQUIRED)

# Each library is every .cpp of its folder: a module is one file pair, and
# adding one needs no edit here.
function(ghtk_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

ghtk_library(htkio Eigen3::Eigen Boost::program_options Threads::Threads)
target_include_directories(htkio PUBLIC ${CMAKE_SOURCE_DIR})
ghtk_library(hmmdefs htkio)
ghtk_library(lattice hmmdefs htkio)
# The paper's own pieces: glove simulator, feature mapping, segmentation
# metrics and the report (SVG, HTML).
ghtk_library(grasp lattice hmmdefs htkio)

# One executable per bin/NAME.cpp, named NAME (HList, HCopy, ...).
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bin/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE grasp lattice hmmdefs htkio)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  list(APPEND TOOL_TARGETS ${tool})
endforeach()

# Benchmarks: bench/NAME.cpp, built but never run by the tests.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(b ${src} NAME_WE)
  add_executable(${b} ${src})
  target_link_libraries(${b} PRIVATE grasp lattice hmmdefs htkio)
  set_target_properties(${b} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()

# Tests: one executable per tests/test_*.cpp, so one module's broken test
# never hides another's.
enable_testing()
include(GoogleTest)
set(GOLDEN_DIR ${CMAKE_SOURCE_DIR}/../shared/htk-golden CACHE PATH "HTK 3.4.1 golden data")
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.cpp)
file(GLOB TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/support/*.cpp)
add_library(testsupport STATIC ${TEST_SUPPORT})
target_link_libraries(testsupport PUBLIC grasp lattice hmmdefs htkio GTest::gtest)
target_compile_definitions(testsupport PUBLIC
  GOLDEN_DIR="${GOLDEN_DIR}"
  TOOL_DIR="${CMAKE_BINARY_DIR}/bin"
  SOURCE_DIR="${CMAKE_SOURCE_DIR}")
foreach(src ${TEST_SOURCES})
  get_filename_component(t ${src} NAME_WE)
  add_executable(${t} ${src})
  target_link_libraries(${t} PRIVATE testsupport GTest::gtest_main)
  if(TOOL_TARGETS)
    add_dependencies(${t} ${TOOL_TARGETS})
  endif()
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
