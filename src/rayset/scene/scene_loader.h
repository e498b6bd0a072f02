#pragma once

#include <string>

#include "rayset/scene/mesh_placement.h"
#include "rayset/scene/scene_setup.h"
#include "rayset/scene/triangle_mesh.h"

namespace rayset::scene {

// A mesh shown on its own: stood on a checkered floor (placement's height and position; by
// default 1 m tall at the origin), in front of a noise-textured back wall, with a noise-textured
// clay material, under a sun and a point light. The view target is the mesh's centre and the
// distance frames it.
SceneSetup MakeMeshScene(TriangleMesh mesh, const MeshPlacement& placement,
                         const std::string& name);

// A mesh where its file puts it, for cameras given in the file's own coordinates: no floor, no
// wall, no rescaling or turning. The clay material, the lights and the view of MakeMeshScene,
// placed from the mesh's bounds (the sun shines along −z, as for a z-up mesh).
SceneSetup MakeMeshSceneAsIs(TriangleMesh mesh, const std::string& name);

// How LoadScene shows a mesh file.
enum class MeshStaging {
  kOnFloor,  // MakeMeshScene with its default placement: stood on a floor, 1 m tall
  kAsIs,     // MakeMeshSceneAsIs
};

// The `SCENE|MESH` argument of the command line:
//   "" or "default"      the built-in scene (default_scene.h);
//   "moving"             the built-in scene with its ball, red sphere and box moving;
//   a path ending .json  a scene description (scene_json.h, docs/scene.md);
//   any other path       a mesh file (PLY, OBJ, … via assimp) shown by MakeMeshScene, stood up
//                        with `mesh_up_axis` as its up axis, or with `staging` kAsIs by
//                        MakeMeshSceneAsIs (`mesh_up_axis` unused).
// Throws InputError naming the file when it is missing or malformed, and for kAsIs with a
// scene that is not a mesh file.
SceneSetup LoadScene(const std::string& spec, char mesh_up_axis = 'y',
                     MeshStaging staging = MeshStaging::kOnFloor);

}  // namespace rayset::scene
