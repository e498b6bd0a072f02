# Reconstruction by rendering (3.3): the renderers of the rayset representations (docs/conventions.md).
rayset_library(render
  SRCS
    # Camera field rendering (6.2-6.4) and its baselines.
    camera_field_render.cc
    camera_field_views.cc
    color_matching.cc
    disparity_search.cc
    drlf.cc
    field_disparities.cc
    field_eval.cc
    field_rays.cc
    plane_sweep.cc
    synthetic_field.cc
    tile_max_map.cc
    # Plenoptic sampling (3.3.1): light slabs and concentric mosaics rendered backward.
    light_slab_layout.cc
    light_slab_renderer.cc
    concentric_mosaic_renderer.cc
    filter_gallery.cc
    # Object centred concentric mosaics (4.1.3).
    occm_renderer.cc
  PUBLIC_DEPS
    rayset_core
    rayset_raysets
    rayset_edit
    rayset_stereo
  TESTS
    camera_field_render_test.cc
    camera_field_views_test.cc
    disparity_search_test.cc
    field_disparities_test.cc
    field_rays_test.cc
    tile_max_map_test.cc
    light_slab_renderer_test.cc
    light_slab_evaluation_test.cc
    concentric_mosaic_renderer_test.cc
    filter_gallery_test.cc
    occm_renderer_test.cc
  TEST_DEPS
    rayset_scene
)
# Disparity searching sets up four references at once (AVX2) with the scalar set-up's
# operations lane by lane; the compiler fuses multiply-adds in scalar code only, so without
# contraction both give the same walks bit for bit (disparity_search_test).
set_source_files_properties(disparity_search.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
