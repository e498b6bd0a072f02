#include "rayset/core/taxonomy.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace rayset {

const char* ToString(ReconstructionFamily family) {
  switch (family) {
    case ReconstructionFamily::kPlenopticSampling:
      return "plenoptic sampling (rayset only)";
    case ReconstructionFamily::kDepthWarping:
      return "depth warping (rayset + depth)";
    case ReconstructionFamily::kTextureMapping:
      return "texture mapping (rayset + 3D proxy)";
    case ReconstructionFamily::kSceneMorphing:
      return "scene morphing (raysets + 2D control features)";
  }
  return "unknown";
}

std::string Describe(const Taxonomy& taxonomy) {
  std::vector<std::string> families;
  for (ReconstructionFamily f : taxonomy.families) families.emplace_back(ToString(f));
  return fmt::format(
      "dimension: {}D\ncontinuity: {}\nclass: {}\nreconstruction families: {}\ntechniques: {}\n",
      taxonomy.dimension, taxonomy.continuous ? "continuous" : "discontinuous",
      fmt::join(taxonomy.classes, ", "), fmt::join(families, "; "),
      fmt::join(taxonomy.techniques, ", "));
}

}  // namespace rayset
