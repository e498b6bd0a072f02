// Spiral texture mapping (4.2) against ray-traced truth: for each mesh and k, PSNR over object
// pixels of held-out views with and without the view-dependent component, uncompressed, with a
// 256-colour palette and with 12-D VQ; sizes beside a two-plane light slab of the same density
// (Eq. 4-12). Prints the tables of docs/spiral.md.
//   spiral_eval [MESH:UP ...]   (default: bunny and parasaurolophus from opencv-doc, up = y)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rayset/core/io/image_io.h"
#include "rayset/core/parallel.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/default_scene.h"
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

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::pair<std::string, char>> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto colon = arg.rfind(':');
    meshes.push_back(colon == std::string::npos ? std::pair{arg, 'y'}
                                                : std::pair{arg.substr(0, colon), arg[colon + 1]});
  }
  if (meshes.empty()) {
    meshes = {
        {scene::kOpenCvDocBunnyPath, 'y'},
        {"/usr/share/doc/opencv-doc/examples/surface_matching/data/parasaurolophus_6700.ply", 'y'}};
  }
  const double pixels_per_m = 128;
  std::printf(
      "threads %d; photos: 100 of 256x256 on a Fibonacci sphere; box faces at %.0f px/m; "
      "8 held-out random views of 320x320\n",
      NumThreads(), pixels_per_m);
  for (const auto& [path, up] : meshes) {
    const scene::Scene scene = spiral::MakeMeshObjectScene(path, up);
    spiral::PhotoRigOptions rig;
    rig.count = 100;
    rig.width = rig.height = 256;
    const std::vector<spiral::Photo> photos = spiral::RenderPhotosAround(scene, rig);
    const std::vector<Truth> truth = RenderTruth(scene, 8);
    const std::vector<spiral::SupportRect> rects =
        spiral::BoxSupportRects(scene.bounds(), 0.02, pixels_per_m);
    for (double k : {1.0 / 16, 1.0 / 24}) {
      spiral::BuildOptions options;
      options.k = k;
      const auto start = std::chrono::steady_clock::now();
      const spiral::SpiralObject raw = spiral::BuildSpiralObject(scene, rects, photos, options);
      const double build_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      spiral::SpiralObject palette = raw, vq = raw;
      Recode(&palette, spiral::VdEncoding::kPalette);
      Recode(&vq, spiral::VdEncoding::kVq);
      double vi = 0, full_raw = 0, full_palette = 0, full_vq = 0;
      spiral::SpiralRenderOptions vi_only;
      vi_only.view_dependent = false;
      for (const Truth& view : truth) {
        ImageU8 rgb;
        spiral::SpiralRenderer(raw).Render(view.camera, vi_only, &rgb);
        vi += spiral::ObjectPsnr(rgb, view.rgb, view.ids) / double(truth.size());
        spiral::SpiralRenderer(raw).Render(view.camera, {}, &rgb);
        full_raw += spiral::ObjectPsnr(rgb, view.rgb, view.ids) / double(truth.size());
        spiral::SpiralRenderer(palette).Render(view.camera, {}, &rgb);
        full_palette += spiral::ObjectPsnr(rgb, view.rgb, view.ids) / double(truth.size());
        spiral::SpiralRenderer(vq).Render(view.camera, {}, &rgb);
        full_vq += spiral::ObjectPsnr(rgb, view.rgb, view.ids) / double(truth.size());
      }
      std::int64_t samples = 0;
      double two_plane = 0;
      for (const spiral::SpiralTextureData& texture : raw.textures) {
        samples += texture.geometry.SampleCount();
        two_plane += raysets::TwoPlaneSampleCount(k, texture.geometry.width_px(),
                                                  texture.geometry.height_px());
      }
      const std::string name = path.substr(path.rfind('/') + 1);
      std::printf(
          "%s k=1/%.0f n=%d build %.1f s | PSNR dB: VI-only %.2f, VI+VD raw %.2f, palette %.2f, "
          "VQ %.2f | sizes KB: VI %.1f, VD raw %.1f, palette %.1f, VQ %.1f | VD samples %lld, "
          "two-plane %.0f (%.1f MB raw), ratio %.3f\n",
          name.c_str(), 1 / k, raw.textures[0].geometry.directions().count(), build_s, vi, full_raw,
          full_palette, full_vq, raw.ViewIndependentBytes() / 1e3, raw.ViewDependentBytes() / 1e3,
          palette.ViewDependentBytes() / 1e3, vq.ViewDependentBytes() / 1e3,
          static_cast<long long>(samples), two_plane, 3 * two_plane / 1e6,
          two_plane / double(samples));
      std::fflush(stdout);
      if (k == 1.0 / 24) {
        ImageU8 rgb;
        spiral::SpiralRenderer(raw).Render(truth[0].camera, {}, &rgb);
        WriteImage(name + "_spiral.png", rgb);
        spiral::SpiralRenderer(raw).Render(truth[0].camera, vi_only, &rgb);
        WriteImage(name + "_spiral_vi.png", rgb);
        WriteImage(name + "_truth.png", truth[0].rgb);
      }
    }
  }
  return 0;
}
