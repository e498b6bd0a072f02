# Reconstruction by rendering (DESIGN.md, 3.3).
rayset_library(render
  SRCS
    # Camera field rendering (6.2-6.4) and its baselines.
    camera_field_render.cc
    camera_field_views.cc
    color_matching.cc
    disparity_search.cc
    drlf.cc
    field_eval.cc
    field_rays.cc
    image_metrics.cc
    plane_sweep.cc
    synthetic_field.cc
    # Object centred concentric mosaics (4.1.3).
    occm_renderer.cc
  PUBLIC_DEPS
    rayset_core
    rayset_raysets
  TESTS
    camera_field_render_test.cc
    camera_field_views_test.cc
    image_metrics_test.cc
    occm_renderer_test.cc
)

# Scene morphing (4.3), its own library: it needs only core/.
add_subdirectory(morph)

# Spiral texture mapping (4.2), its own library: it builds on raysets/ and scene/.
add_subdirectory(spiral)
