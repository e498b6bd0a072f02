rayset_library(core
  SRCS
    attributes.cc
    camera.cc
    image_metrics.cc
    lattice.cc
    module_loader.cc
    parallel.cc
    progress.cc
    rayset.cc
    srgb.cc
    taxonomy.cc
    io/binary_container.cc
    io/image_io.cc
    io/jpeg_codec.cc
    io/opencv_media.cc
    io/png_codec.cc
    io/transforms.cc
    io/pfm.cc
    io/atomic_file.cc
    io/image_integrity.cc
    io/wav.cc
    io/video_io.cc
  PUBLIC_DEPS
    Eigen3::Eigen
    opencv_core
    opencv_imgproc
    fmt::fmt
    nlohmann_json::nlohmann_json
    OpenMP::OpenMP_CXX
  PRIVATE_DEPS
    PNG::PNG
    JPEG::JPEG
    ${CMAKE_DL_LIBS}
  TESTS
    attributes_test.cc
    camera_test.cc
    image_metrics_test.cc
    image_test.cc
    lattice_test.cc
    progress_test.cc
    srgb_test.cc
    io/binary_container_test.cc
    io/image_codecs_test.cc
    io/image_io_test.cc
    io/pfm_test.cc
    io/atomic_file_test.cc
    io/image_integrity_test.cc
    io/transforms_test.cc
    io/wav_test.cc
    io/video_io_test.cc
  TEST_DEPS
    opencv_imgcodecs
    opencv_videoio
)

# OpenCV's imgcodecs and videoio are loaded on first use, from this module (io/opencv_media.h,
# module_loader.h), so that a command that needs neither does not load their libraries.
add_library(rayset_opencv_media MODULE io/opencv_media_module.cc)
target_include_directories(rayset_opencv_media PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rayset_opencv_media PRIVATE opencv_imgcodecs opencv_videoio rayset_warnings)
set_target_properties(rayset_opencv_media PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(rayset_core rayset_opencv_media)
set_source_files_properties(
  io/opencv_media.cc PROPERTIES COMPILE_DEFINITIONS
                                RAYSET_OPENCV_MEDIA_MODULE="$<TARGET_FILE:rayset_opencv_media>")
if(RAYSET_BUILD_TESTS)
  set_source_files_properties(
    io/video_io_test.cc
    PROPERTIES COMPILE_DEFINITIONS
               RAYSET_VIDEO_PLAYS_SCRIPT="${PROJECT_SOURCE_DIR}/tools/browser/video_plays.cjs")
endif()
