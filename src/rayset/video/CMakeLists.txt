# Novel video from a rig (thesis 6.5.4–6.5.5, 7.2.1): the disparities of the field over time
# checked across time, wanted views in space and time, rendered from the field of their time.
rayset_library(video
  SRCS
    moved_pixels.cc
    novel_video.cc
    optical_flow.cc
    space_time_path.cc
    step_disparities.cc
    stereo_motion.cc
  PUBLIC_DEPS
    rayset_capture
    rayset_render
  PRIVATE_DEPS
    opencv_imgproc
  TESTS
    moved_pixels_test.cc
    novel_video_test.cc
    space_time_path_test.cc
    step_disparities_test.cc
    stereo_motion_test.cc
  TEST_DEPS
    rayset_scene
)

# OpenCV's video module (and its dnn and protobuf) is loaded on first use, from this module
# (optical_flow.h, core/module_loader.h), so that commands that follow no motion do not load it.
add_library(rayset_optical_flow MODULE optical_flow_module.cc)
target_include_directories(rayset_optical_flow PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rayset_optical_flow PRIVATE opencv_video opencv_core rayset_warnings)
set_target_properties(rayset_optical_flow PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(rayset_video rayset_optical_flow)
set_source_files_properties(
  optical_flow.cc PROPERTIES COMPILE_DEFINITIONS
                             RAYSET_OPTICAL_FLOW_MODULE="$<TARGET_FILE:rayset_optical_flow>")
