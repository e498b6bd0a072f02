# Object centred concentric mosaics (4.1) of a ray-traced object: building them from the scene
# (by ray sampling or from depth parallel images), orbit paths, and the comparison of OCCM views
# with ray tracing. The mosaics themselves are raysets/occm.h, their renderer render/.
rayset_library(occm
  SRCS
    occm_build.cc
    occm_evaluation.cc
    occm_orbit.cc
  PUBLIC_DEPS
    rayset_core
    rayset_raysets
    rayset_render
    rayset_scene
  TESTS
    occm_build_test.cc
    occm_evaluation_test.cc
    occm_orbit_test.cc
)
