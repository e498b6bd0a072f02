# The morph evaluated on a ray-traced scene (4.3.5): the regions from its known geometry, the truth
# from the ray tracer. Apart from rayset_morph so that the morph itself needs only core/.
rayset_library(morph_traced
  SRCS
    morph_traced_scene.cc
  PUBLIC_DEPS
    rayset_morph
    rayset_scene
  TESTS
    morph_traced_evaluation_test.cc
)
