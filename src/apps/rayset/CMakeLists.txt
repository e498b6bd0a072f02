# The `rayset` binary: main.cc plus one file per subcommand.
add_executable(rayset
  main.cc
  app.cc
  demo.cc
  html_report.cc
  stdout_capture.cc
  info.cc
  lightfield.cc
  mosaic.cc
  plenoptic_cli.cc
  morph.cc
  morph_eval.cc
  scene.cc
  scene_rig.cc
  spiral.cc
  occm.cc
  cli_util.cc
  stereo.cc
  stereo_eval.cc
  mvs.cc
  render.cc
  field.cc
  video.cc
)
target_include_directories(rayset PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rayset PRIVATE rayset_core rayset_scene rayset_stereo CLI11::CLI11 rayset_warnings)
target_link_libraries(rayset PRIVATE rayset_morph_traced)
target_link_libraries(rayset PRIVATE rayset_raysets)
target_link_libraries(rayset PRIVATE rayset_spiral)
target_link_libraries(rayset PRIVATE rayset_render)
target_link_libraries(rayset PRIVATE rayset_capture)
target_link_libraries(rayset PRIVATE rayset_video)
target_link_libraries(rayset PRIVATE rayset_occm)
set_target_properties(rayset PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
rayset_precompiled_headers(rayset code)

if(RAYSET_BUILD_TESTS)
  # Command-line tests run the built binary: one _test.cc per subcommand file.
  add_executable(rayset_cli_test
    cli_test_util.cc
    info_test.cc
    lightfield_test.cc
    mosaic_test.cc
    morph_test.cc
    scene_test.cc
    scene_rig_test.cc
    spiral_test.cc
    occm_test.cc
    cli_util_test.cc
    main_test.cc
    stereo_test.cc
    stereo_eval_test.cc
    mvs_test.cc
    render_test.cc
    field_test.cc
    video_test.cc
    ${PROJECT_SOURCE_DIR}/src/rayset/capture/testing.cc
  )
  target_include_directories(rayset_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
  rayset_precompiled_headers(rayset_cli_test test)
  target_link_libraries(rayset_cli_test PRIVATE rayset_core opencv_videoio GTest::gtest_main
                                              rayset_warnings)
  target_sources(rayset_cli_test PRIVATE cli_util.cc)
  target_link_libraries(rayset_cli_test PRIVATE rayset_morph)
  target_link_libraries(rayset_cli_test PRIVATE rayset_raysets)
  target_link_libraries(rayset_cli_test PRIVATE rayset_render)
  target_link_libraries(rayset_cli_test PRIVATE rayset_scene)
  target_link_libraries(rayset_cli_test PRIVATE rayset_capture)
  target_compile_definitions(rayset_cli_test PRIVATE RAYSET_BINARY="$<TARGET_FILE:rayset>"
                                                     RAYSET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  add_dependencies(rayset_cli_test rayset)
  gtest_discover_tests(rayset_cli_test DISCOVERY_TIMEOUT 120 PROPERTIES LABELS cli)
endif()
