rayset_library(capture
  SRCS
    background.cc
    calibration.cc
    deinterlace.cc
    field_steps.cc
    frame_reader.cc
    normal_equations.cc
    picture_sequence.cc
    rectified_view.cc
    rig.cc
    rig_calibration.cc
    rig_files.cc
    rig_rectification.cc
    rig_field.cc
    rotations_from_matches.cc
    synchronisation.cc
    vanishing_points.cc
  PUBLIC_DEPS
    rayset_core
  PRIVATE_DEPS
    opencv_features2d
    opencv_calib3d
  TESTS
    calibration_test.cc
    deinterlace_test.cc
    field_steps_test.cc
    rig_test.cc
    rig_files_test.cc
    rectified_view_test.cc
    rotations_from_matches_test.cc
    synchronisation_test.cc
    vanishing_points_test.cc
    testing.cc
  TEST_DEPS
    rayset_scene
)
# frame_reader.cc calls cv::VideoCapture through its virtual members without linking videoio
# (core/io/opencv_media.h), so the typeinfo UBSan's vptr check refers to is not linked: that
# one check is left out of this file.
if(RAYSET_SANITIZE MATCHES "undefined")
  set_source_files_properties(frame_reader.cc PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
