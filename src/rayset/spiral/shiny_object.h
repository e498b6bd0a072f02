#pragma once

#include <string>

#include "rayset/scene/material.h"
#include "rayset/scene/scene.h"

namespace rayset::spiral {

// The glossy material of the mesh-file object: a noise albedo between two tones and white
// Blinn-Phong highlights of exponent 60.
scene::Material ShinyMaterial();
// The same albedo without highlights: a Lambertian object (`spiral build MESH --matte`).
scene::Material MatteMaterial();

// The isolated object the CLI and the evaluations build from a mesh: the mesh stood up (its
// `up_axis` onto +z, 1 m tall, base centred at the origin) with `material`, lit by two point
// lights and a directional one plus ambient light, no floor.
scene::Scene MakeMeshObjectScene(const std::string& mesh_path, char up_axis = 'y',
                                 const scene::Material& material = ShinyMaterial());

}  // namespace rayset::spiral
