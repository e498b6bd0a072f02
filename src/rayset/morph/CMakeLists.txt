# Scene morphing (4.3), its own library: layer-based morphing with the feature-based and
# cross-dissolve baselines. It needs only core/.
rayset_library(morph
  SRCS
    cross_dissolve.cc
    feature_morph.cc
    field_warp.cc
    hierarchical_fit.cc
    layer_morph.cc
    layered_image.cc
    morph_evaluation.cc
    morph_image_metrics.cc
    morph_regions.cc
    morph_regions_from_geometry.cc
    morph_synthetic_scene.cc
    region_scanline.cc
    vertex_path_blending.cc
  PUBLIC_DEPS
    rayset_core
  TESTS
    cross_dissolve_test.cc
    feature_morph_test.cc
    field_warp_test.cc
    hierarchical_fit_test.cc
    layer_morph_test.cc
    layered_image_test.cc
    morph_evaluation_test.cc
    morph_regions_from_geometry_test.cc
    morph_regions_test.cc
    region_scanline_test.cc
    vertex_path_blending_test.cc
)

# The evaluation on a ray-traced scene, which needs scene/.
add_subdirectory(traced)
