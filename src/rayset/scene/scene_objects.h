#pragma once

#include <string>

#include "rayset/scene/scene.h"

namespace rayset::scene {

// Finding one object of a scene and taking it out: the object-centred methods (OCCM, spiral
// textures) are built of one mesh object.

// The id of the object `name_or_id` names (its name, or its index in scene.objects()); "" picks
// the scene's only mesh. Throws InputError listing the objects when there is no such object or
// "" is ambiguous.
int FindObject(const Scene& scene, const std::string& name_or_id);

// The mesh of object `object_id`. Throws InputError when there is no such object or it is not a
// mesh; `purpose` ends the message ("an OCCM is built around a mesh object").
const TriangleMesh& ObjectMesh(const Scene& scene, int object_id, const std::string& purpose);

// The object `object_id` of a scene on its own, with the scene's lights and ambient light.
// `material` replaces its own when given. Throws InputError as ObjectMesh does.
Scene IsolateMeshObject(const Scene& scene, int object_id, const std::string& purpose,
                        const Material* material = nullptr);

// The number of edges of the mesh that belong to one triangle only, after merging vertices at
// the same position (up to 10⁻⁷ of the mesh's size): 0 for a closed mesh.
int CountBoundaryEdges(const TriangleMesh& mesh);

}  // namespace rayset::scene
