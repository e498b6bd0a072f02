// Spiral texture mapping (4.2) against ray-traced truth: for each mesh and k, the silhouette IoU
// of held-out views and their PSNR over the union of both object masks (a pixel only one of them
// shows as object costs its whole colour) and over the truth's object pixels, with and without the
// view-dependent component, uncompressed, with a 256-colour palette and with 12-D VQ; sizes beside
// a two-plane light slab of the same density (Eq. 4-12); then the same object made matte (k = 1/24,
// uncompressed). Prints the tables of docs/spiral.md.
//   spiral_eval [MESH:UP | knot:NAME ...]
// Default: bunny and parasaurolophus from opencv-doc (up = y) and the knotted tubes cinquefoil,
// torus-3-4 and torus-3-5 (scene/tube_mesh.h), each written to ./knot_NAME.obj so that the CLI
// can be run on the same file.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rayset/core/io/image_io.h"
#include "rayset/core/parallel.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/default_scene.h"
#include "rayset/scene/mesh_io.h"
#include "rayset/scene/tube_mesh.h"
#include "rayset/spiral/shiny_object.h"
#include "rayset/spiral/spiral_build.h"
#include "rayset/spiral/spiral_compress.h"
#include "rayset/spiral/spiral_render.h"

using namespace rayset;

namespace {

struct Truth {
  PinholeCamera camera;
  ImageU8 rgb;
  Image<std::int32_t> ids;
};

std::vector<Truth> RenderTruth(const scene::Scene& scene, int count) {
  std::vector<Truth> views;
  for (const PinholeCamera& camera : spiral::HeldOutCameras(scene.bounds(), count, 320)) {
    const scene::RenderedView view = scene::RenderPinhole(scene, camera, {});
    views.push_back({camera, LinearToSrgb8(view.color), view.object_id});
  }
  return views;
}

void Recode(spiral::SpiralObject* object, spiral::VdEncoding encoding) {
  for (spiral::SpiralTextureData& texture : object->textures) {
    texture.code = encoding == spiral::VdEncoding::kPalette ? spiral::EncodePalette(texture.vd, {})
                                                            : spiral::EncodeVq(texture.vd, {});
    std::vector<int> w, h;
    for (const ImageU8& image : texture.vd) {
      w.push_back(image.width());
      h.push_back(image.height());
    }
    texture.vd = spiral::Decode(texture.code, w, h);
  }
}

// The means over the views of a render against the truth.
struct Scores {
  double iou = 0, union_db = 0, truth_db = 0;
  int outline_px = 0;  // pixels a view that only one mask shows as object
};

Scores Evaluate(const spiral::SpiralObject& object, const std::vector<Truth>& truth,
                bool view_dependent) {
  const spiral::SpiralRenderer renderer(object);
  spiral::SpiralRenderOptions options;
  options.view_dependent = view_dependent;
  Scores scores;
  const double share = 1.0 / double(truth.size());
  for (const Truth& view : truth) {
    ImageU8 rgb, mask;
    renderer.Render(view.camera, options, &rgb, &mask);
    const spiral::TruthComparison c = spiral::CompareWithTruth(rgb, mask, view.rgb, view.ids);
    scores.iou += share * c.iou;
    scores.union_db += share * c.union_psnr_db;
    scores.truth_db += share * c.truth_psnr_db;
    scores.outline_px += c.render_only_px + c.truth_only_px;
  }
  scores.outline_px = int(std::lround(scores.outline_px * share));
  return scores;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    args = {std::string(scene::kOpenCvDocBunnyPath) + ":y",
            "/usr/share/doc/opencv-doc/examples/surface_matching/data/parasaurolophus_6700.ply:y",
            "knot:cinquefoil", "knot:torus-3-4", "knot:torus-3-5"};
  }
  std::vector<std::pair<std::string, char>> meshes;
  for (const std::string& arg : args) {
    const auto colon = arg.rfind(':');
    if (arg.rfind("knot:", 0) == 0) {
      const std::string name = arg.substr(5), path = "knot_" + name + ".obj";
      scene::WriteObjMesh(path, scene::MakeKnotTube(name));
      meshes.push_back({path, 'y'});
    } else {
      meshes.push_back(colon == std::string::npos
                           ? std::pair{arg, 'y'}
                           : std::pair{arg.substr(0, colon), arg[colon + 1]});
    }
  }
  const double pixels_per_m = 128;
  std::printf(
      "threads %d; photos: 100 of 256x256 on a Fibonacci sphere; box faces at %.0f px/m; "
      "8 held-out random views of 320x320\n",
      NumThreads(), pixels_per_m);
  for (const auto& [path, up] : meshes) {
    const std::string name = path.substr(path.rfind('/') + 1);
    spiral::PhotoRigOptions rig;
    rig.count = 100;
    rig.width = rig.height = 256;
    for (const bool matte : {false, true}) {
      const scene::Scene scene = spiral::MakeMeshObjectScene(
          path, up, matte ? spiral::MatteMaterial() : spiral::ShinyMaterial());
      const std::vector<spiral::Photo> photos = spiral::RenderPhotosAround(scene, rig);
      const std::vector<Truth> truth = RenderTruth(scene, 8);
      const std::vector<spiral::SupportRect> rects =
          spiral::BoxSupportRects(scene.bounds(), 0.02, pixels_per_m);
      for (double k :
           matte ? std::vector<double>{1.0 / 24} : std::vector<double>{1.0 / 16, 1.0 / 24}) {
        spiral::BuildOptions options;
        options.k = k;
        const auto start = std::chrono::steady_clock::now();
        const spiral::SpiralObject raw = spiral::BuildSpiralObject(scene, rects, photos, options);
        const double build_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const Scores vi = Evaluate(raw, truth, false), full = Evaluate(raw, truth, true);
        if (matte) {
          std::printf(
              "%s matte k=1/%.0f build %.1f s | IoU %.4f, %d outline px a view | PSNR over both "
              "masks dB: VI-only %.2f, VI+VD %.2f | over the truth's: VI-only %.2f, VI+VD %.2f\n",
              name.c_str(), 1 / k, build_s, full.iou, full.outline_px, vi.union_db, full.union_db,
              vi.truth_db, full.truth_db);
          std::fflush(stdout);
          continue;
        }
        spiral::SpiralObject palette = raw, vq = raw;
        Recode(&palette, spiral::VdEncoding::kPalette);
        Recode(&vq, spiral::VdEncoding::kVq);
        const Scores full_palette = Evaluate(palette, truth, true),
                     full_vq = Evaluate(vq, truth, true);
        std::int64_t samples = 0;
        double two_plane = 0;
        for (const spiral::SpiralTextureData& texture : raw.textures) {
          samples += texture.geometry.SampleCount();
          two_plane += raysets::TwoPlaneSampleCount(k, texture.geometry.width_px(),
                                                    texture.geometry.height_px());
        }
        std::printf(
            "%s shiny k=1/%.0f n=%d build %.1f s | IoU %.4f, %d outline px a view | PSNR over "
            "both masks dB: VI-only %.2f, VI+VD raw %.2f, palette %.2f, VQ %.2f | over the "
            "truth's: VI-only %.2f, VI+VD raw %.2f | sizes KB: VI %.1f, VD raw %.1f, palette "
            "%.1f, VQ %.1f | VD samples %lld, two-plane %.0f (%.1f MB raw), ratio %.3f\n",
            name.c_str(), 1 / k, raw.textures[0].geometry.directions().count(), build_s, full.iou,
            full.outline_px, vi.union_db, full.union_db, full_palette.union_db, full_vq.union_db,
            vi.truth_db, full.truth_db, raw.ViewIndependentBytes() / 1e3,
            raw.ViewDependentBytes() / 1e3, palette.ViewDependentBytes() / 1e3,
            vq.ViewDependentBytes() / 1e3, static_cast<long long>(samples), two_plane,
            3 * two_plane / 1e6, two_plane / double(samples));
        std::fflush(stdout);
        if (k == 1.0 / 24) {
          ImageU8 rgb;
          spiral::SpiralRenderOptions vi_only;
          vi_only.view_dependent = false;
          spiral::SpiralRenderer(raw).Render(truth[0].camera, {}, &rgb);
          WriteImage(name + "_spiral.png", rgb);
          spiral::SpiralRenderer(raw).Render(truth[0].camera, vi_only, &rgb);
          WriteImage(name + "_spiral_vi.png", rgb);
          WriteImage(name + "_truth.png", truth[0].rgb);
        }
      }
    }
  }
  return 0;
}
