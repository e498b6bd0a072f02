# rayset_library(NAME SRCS ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...] [TESTS ...] [TEST_DEPS ...])
# One static library per folder (target rayset_NAME), and one GoogleTest executable
# (rayset_NAME_test) with the folder's *_test.cc files, registered with CTest.
function(rayset_library name)
  cmake_parse_arguments(ARG "" "" "SRCS;PUBLIC_DEPS;PRIVATE_DEPS;TESTS;TEST_DEPS" ${ARGN})
  add_library(rayset_${name} STATIC ${ARG_SRCS})
  target_include_directories(rayset_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(rayset_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                                                                     rayset_warnings)
  rayset_precompiled_headers(rayset_${name} code)
  if(ARG_TESTS AND RAYSET_BUILD_TESTS)
    add_executable(rayset_${name}_test ${ARG_TESTS})
    target_link_libraries(rayset_${name}_test PRIVATE rayset_${name} ${ARG_TEST_DEPS}
                                                      GTest::gtest_main rayset_warnings)
    rayset_precompiled_headers(rayset_${name}_test test)
    target_compile_definitions(rayset_${name}_test
                               PRIVATE RAYSET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
    gtest_discover_tests(rayset_${name}_test DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${name})
  endif()
endfunction()
