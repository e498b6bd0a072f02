# Novel video from a rig (thesis 6.5.4–6.5.5, 7.2.1): the disparities of the field over time
# checked across time, wanted views in space and time, rendered from the field of their time.
rayset_library(video
  SRCS
    moved_pixels.cc
    novel_video.cc
    space_time_path.cc
    step_disparities.cc
    stereo_motion.cc
  PUBLIC_DEPS
    rayset_capture
    rayset_render
  PRIVATE_DEPS
    opencv_video
  TESTS
    moved_pixels_test.cc
    novel_video_test.cc
    space_time_path_test.cc
    step_disparities_test.cc
    stereo_motion_test.cc
  TEST_DEPS
    rayset_scene
)
