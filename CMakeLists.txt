cmake_minimum_required(VERSION 3.25)
project(rayset VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RAYSET_BUILD_TESTS "Build the unit tests" ON)
option(RAYSET_BUILD_BENCH "Build the benchmarks" ON)
# The binary is built on the machine that runs it (CI builds its own), so `native` suits both;
# set e.g. -DRAYSET_MARCH=x86-64-v3 to build for other machines.
set(RAYSET_MARCH "native" CACHE STRING "Value of -march for Release builds (empty: none)")

include(CheckCXXCompilerFlag)
add_library(rayset_warnings INTERFACE)
target_compile_options(rayset_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
# GCC 12 reports its own AVX-512 intrinsics, inlined from Eigen under -march=native, as "may be
# used uninitialized" (about 220 false reports in a build); clang's -Wsometimes-uninitialized,
# on in the sanitizer builds, keeps checking our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(rayset_warnings INTERFACE -Wno-maybe-uninitialized)
endif()
if(RAYSET_MARCH)
  check_cxx_compiler_flag("-march=${RAYSET_MARCH}" RAYSET_HAS_MARCH)
  if(RAYSET_HAS_MARCH)
    add_compile_options("$<$<CONFIG:Release>:-march=${RAYSET_MARCH}>")
  endif()
endif()
add_compile_options("$<$<CONFIG:Release>:-O3>")
# Each binary loads only the shared libraries it calls into (Debian's linker keeps every one named).
add_link_options("LINKER:--as-needed")

# Sanitizer builds (`make check-sanitizers`, `make fuzz`): every target, the libraries included,
# instrumented with -fsanitize=<list>, e.g. address,undefined or thread. Undefined behaviour stops
# the program like the other sanitizers' findings, so a test that triggers it fails.
set(RAYSET_SANITIZE "" CACHE STRING "Value of -fsanitize= for every target (empty: none)")
if(RAYSET_SANITIZE)
  add_compile_options(-fsanitize=${RAYSET_SANITIZE} -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${RAYSET_SANITIZE})
  if(RAYSET_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
# libFuzzer targets (fuzz/, `make fuzz`): clang only; every library is built with coverage
# instrumentation for them.
option(RAYSET_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(RAYSET_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAYSET_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d features2d video)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
if(RAYSET_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
if(RAYSET_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(RaysetPrecompiledHeaders)
include(RaysetLibrary)

add_subdirectory(src/rayset)
add_subdirectory(src/apps/rayset)
if(RAYSET_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RAYSET_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()
