#pragma once

#include <string>

#include "rayset/scene/material.h"
#include "rayset/scene/scene.h"

namespace rayset::spiral {

// The glossy material of MakeShinyObjectScene: a noise albedo between two tones and white
// Blinn-Phong highlights of exponent 60.
scene::Material ShinyMaterial();

// The isolated shiny object the CLI and the evaluations build from a mesh: the mesh stood up
// (its `up_axis` onto +z, 1 m tall, base centred at the origin) with a glossy material (a noise
// albedo between two tones, white Blinn-Phong highlights of exponent 60), lit by two point
// lights and a directional one plus ambient light, no floor.
scene::Scene MakeShinyObjectScene(const std::string& mesh_path, char up_axis = 'y');

}  // namespace rayset::spiral
