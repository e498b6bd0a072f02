# Precompiled headers. The standard, Eigen, OpenCV, fmt and nlohmann/json headers that nearly
# every file includes are most of its compile time (a raysets/ file: 5.2 s, 2.8 s with them
# precompiled; GCC 12, -O3), so they are parsed once per build: one precompiled header for the
# libraries, the CLI and the benchmarks, one for the tests (GoogleTest added), each reused by
# every target of its kind. -DRAYSET_PRECOMPILE_HEADERS=OFF builds without them, which checks
# that every file includes what it uses.
option(RAYSET_PRECOMPILE_HEADERS "Precompile the headers nearly every file includes" ON)

set(RAYSET_COMMON_HEADERS
    <algorithm> <array> <cmath> <cstdint> <cstdio> <filesystem> <fstream> <limits> <memory>
    <numbers> <random> <string> <vector>
    <Eigen/Geometry> <opencv2/core.hpp> <opencv2/imgproc.hpp> <fmt/format.h> <nlohmann/json.hpp>)

# rayset_pch_NAME: a target with nothing but the precompiled header, built with the flags every
# target of the project has (those of rayset_core's dependencies and the warnings).
function(rayset_pch_target name)
  add_library(rayset_pch_${name} STATIC ${PROJECT_SOURCE_DIR}/cmake/precompiled_headers.cc)
  target_link_libraries(rayset_pch_${name} PRIVATE Eigen3::Eigen opencv_core opencv_imgproc
                        fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX rayset_warnings
                        ${ARGN})
endfunction()

if(RAYSET_PRECOMPILE_HEADERS)
  rayset_pch_target(code)
  target_precompile_headers(rayset_pch_code PRIVATE ${RAYSET_COMMON_HEADERS})
  if(RAYSET_BUILD_TESTS)
    rayset_pch_target(test GTest::gtest)
    target_precompile_headers(rayset_pch_test PRIVATE ${RAYSET_COMMON_HEADERS} <gtest/gtest.h>)
  endif()
endif()

# Compiles `target` with the precompiled header of `kind`: code or test.
function(rayset_precompiled_headers target kind)
  if(RAYSET_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} REUSE_FROM rayset_pch_${kind})
  endif()
endfunction()
