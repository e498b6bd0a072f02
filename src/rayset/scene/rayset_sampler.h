#pragma once

#include "rayset/core/attributes.h"
#include "rayset/core/rayset.h"
#include "rayset/scene/scene.h"

namespace rayset::scene {

// Samples any rayset from the scene: for every lattice sample u, traces the ray S(u) and stores
// the channels color (3, linear RGB), depth (1, distance along the ray, +inf: no hit), normal
// (3, zero: no hit) and object_id (1, −1: no hit) of core/attributes.h, indexed by the
// lattice's linear sample index. In parallel over blocks of samples; deterministic. Shows
// progress labelled `progress_label` when non-empty.
AttributeStore SampleRayset(const Scene& scene, const Rayset& rayset, const ShadingOptions& shading,
                            const char* progress_label = "");

}  // namespace rayset::scene
