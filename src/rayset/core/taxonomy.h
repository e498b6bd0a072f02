#pragma once

#include <string>
#include <vector>

namespace rayset {

// The four families of scene reconstruction of Fig. 3-3 / 3-4, by the information they need.
enum class ReconstructionFamily {
  kPlenopticSampling,  // the rayset alone (light field, panorama, concentric mosaics)
  kDepthWarping,       // plus per-sample depth (3D warping, OCCM, camera-field searches)
  kTextureMapping,     // plus a 3D proxy (view-dependent and spiral texture mapping)
  kSceneMorphing,      // plus 2D control features (view and layer-based morphing)
};

const char* ToString(ReconstructionFamily family);

// Where a rayset stands in the taxonomy of Figs. 3-1 and 3-2.
struct Taxonomy {
  // The dimension of the parameter space (Fig. 3-1).
  int dimension = 0;
  // Whether the support function is continuous (Fig. 3-1).
  bool continuous = true;
  // For 2D continuous raysets, the classes of Fig. 3-2 it belongs to, e.g. {"planar image",
  // "single centre of projection"}; for others, the name of its class in Fig. 3-1.
  std::vector<std::string> classes;
  // Reconstruction families of Fig. 3-4 that apply to it.
  std::vector<ReconstructionFamily> families;
  // Rendering techniques of Fig. 3-3 that apply: "backward", "forward".
  std::vector<std::string> techniques;
};

// A multi-line human-readable description (used by `rayset info`).
std::string Describe(const Taxonomy& taxonomy);

}  // namespace rayset
