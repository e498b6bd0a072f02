rayset_library(scene
  SRCS
    camera_render.cc
    camera_rig.cc
    checkerboard.cc
    click_track.cc
    default_scene.cc
    field_dataset.cc
    rig_dataset.cc
    light.cc
    material.cc
    mesh_io.cc
    mesh_placement.cc
    motion.cc
    rayset_sampler.cc
    scene.cc
    scene_json.cc
    scene_loader.cc
    scene_objects.cc
    shapes.cc
    synthetic_rig.cc
    texture.cc
    triangle_mesh.cc
    tube_mesh.cc
  PUBLIC_DEPS
    rayset_core
  PRIVATE_DEPS
    embree
  TESTS
    camera_render_test.cc
    camera_rig_test.cc
    checkerboard_test.cc
    click_track_test.cc
    default_scene_test.cc
    field_dataset_test.cc
    rig_dataset_test.cc
    material_test.cc
    mesh_io_test.cc
    motion_test.cc
    rayset_sampler_test.cc
    scene_json_test.cc
    scene_loader_test.cc
    scene_objects_test.cc
    scene_test.cc
    synthetic_rig_test.cc
    texture_test.cc
    tube_mesh_test.cc
  TEST_DEPS
    opencv_calib3d
)

# assimp is loaded on first use, from this module (mesh_import.h, core/module_loader.h), so that
# a command that reads no mesh file does not load and relocate it.
add_library(rayset_mesh_import MODULE mesh_import_module.cc)
target_include_directories(rayset_mesh_import PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rayset_mesh_import PRIVATE assimp::assimp Eigen3::Eigen rayset_warnings)
set_target_properties(rayset_mesh_import PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(rayset_scene rayset_mesh_import)
set_source_files_properties(
  mesh_io.cc PROPERTIES COMPILE_DEFINITIONS
                        RAYSET_MESH_IMPORT_MODULE="$<TARGET_FILE:rayset_mesh_import>")
