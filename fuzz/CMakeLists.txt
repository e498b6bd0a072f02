# One libFuzzer target per parser of outside data, each a CTest test (label `fuzz`) that runs for
# RAYSET_FUZZ_SECONDS from its seed corpus fuzz/corpus/NAME. New inputs libFuzzer finds go to
# the build folder's corpus/NAME, crash inputs to artifacts/; the seeds in the repository are
# only read. Limits: 1 GiB of memory (RSS and single allocations), 10 s per input.
set(RAYSET_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz test runs")

# `fuzzers` builds them all and only what they need (not the CLI).
add_custom_target(fuzzers)
add_library(rayset_fuzz_input STATIC fuzz_input.cc)
target_link_libraries(rayset_fuzz_input PUBLIC rayset_core PRIVATE rayset_warnings)

function(rayset_fuzzer name)
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_link_libraries(${name}_fuzzer PRIVATE rayset_fuzz_input ${ARGN} rayset_warnings)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name}_fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  file(MAKE_DIRECTORY ${work} ${artifacts})
  add_test(NAME fuzz_${name}
           COMMAND ${name}_fuzzer ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -max_total_time=${RAYSET_FUZZ_SECONDS} -rss_limit_mb=1024
                   -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1
                   -artifact_prefix=${artifacts}/${name}-)
  math(EXPR limit "${RAYSET_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${limit})
endfunction()

rayset_fuzzer(pfm rayset_core)
rayset_fuzzer(image rayset_core)
rayset_fuzzer(transforms rayset_core)
rayset_fuzzer(morph_regions rayset_morph)
rayset_fuzzer(scene_json rayset_scene)
rayset_fuzzer(rayset_file rayset_raysets)
rayset_fuzzer(occm rayset_raysets)
rayset_fuzzer(spiral_file rayset_spiral)
rayset_fuzzer(support_rects rayset_spiral)
rayset_fuzzer(rig rayset_capture)
rayset_fuzzer(rig_files rayset_capture)
rayset_fuzzer(field_steps rayset_capture)
rayset_fuzzer(space_time_path rayset_video)
