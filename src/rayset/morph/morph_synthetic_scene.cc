#include "rayset/morph/morph_synthetic_scene.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/parallel.h"

namespace rayset::morph {
namespace {

using Rgb = Eigen::Vector3d;

// Background texture at background coordinates (x, y): smooth colour waves under a checker.
Rgb Background(double x, double y) {
  const double checker = (int(std::floor(x / 8)) + int(std::floor(y / 8))) % 2 == 0 ? 1.0 : 0.8;
  return checker * Rgb(0.45 + 0.3 * std::sin(x / 9.0) + 0.1 * std::sin(y / 5.0),
                       0.45 + 0.3 * std::cos(y / 11.0 + x / 23.0),
                       0.5 + 0.25 * std::sin((x + y) / 13.0));
}

// Box texture at (u, v) ∈ [0, 1]²: stripes and a disc, in other colours than the background.
Rgb Box(double u, double v) {
  const double stripe = int(std::floor(u * 6)) % 2 == 0 ? 1.0 : 0.55;
  const double r2 = (u - 0.5) * (u - 0.5) + (v - 0.4) * (v - 0.4);
  if (r2 < 0.06) return Rgb(0.95, 0.9, 0.2);
  return stripe * Rgb(0.85, 0.25 + 0.4 * v, 0.3);
}

Polygon2 Rectangle(double x0, double y0, double x1, double y1) {
  return {Point2(x0, y0), Point2(x1, y0), Point2(x1, y1), Point2(x0, y1)};
}

Eigen::Vector4d BoxAt(const SlidingBoxSceneOptions& o, double t) {
  return (1 - t) * o.box_a + t * o.box_b;
}

bool InBox(const Eigen::Vector4d& box, double x, double y) {
  return x >= box[0] && x < box[2] && y >= box[1] && y < box[3];
}

}  // namespace

ImageU8 MorphSyntheticScene::RenderAt(double t) const {
  const SlidingBoxSceneOptions& o = options;
  const Eigen::Vector4d box = BoxAt(o, t);
  const double shift = t * o.background_shift_px;
  const int n = o.supersampling;
  ImageU8 image(o.width, o.height, 3);
  ParallelFor(0, o.height, [&](std::int64_t j) {
    for (int i = 0; i < o.width; ++i) {
      Rgb sum = Rgb::Zero();
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          const double x = i + (sx + 0.5) / n, y = j + (sy + 0.5) / n;
          sum += InBox(box, x, y)
                     ? Box((x - box[0]) / (box[2] - box[0]), (y - box[1]) / (box[3] - box[1]))
                     : Background(x - shift, y);
        }
      }
      for (int c = 0; c < 3; ++c)
        image.at(i, int(j), c) =
            std::uint8_t(std::lround(255 * std::clamp(sum[c] / (n * n), 0.0, 1.0)));
    }
  });
  return image;
}

ImageU8 MorphSyntheticScene::OneViewOnlyMask(double t) const {
  const SlidingBoxSceneOptions& o = options;
  const Eigen::Vector4d box = BoxAt(o, t);
  ImageU8 mask(o.width, o.height, 1);
  for (int j = 0; j < o.height; ++j) {
    for (int i = 0; i < o.width; ++i) {
      const double x = i + 0.5, y = j + 0.5;
      if (InBox(box, x, y)) continue;
      const double bx = x - t * o.background_shift_px;  // background coordinate, = x in A
      const bool hidden_in_a = InBox(o.box_a, bx, y);
      const bool hidden_in_b = InBox(o.box_b, bx + o.background_shift_px, y);
      if (hidden_in_a || hidden_in_b) mask.at(i, j) = 255;
    }
  }
  return mask;
}

MorphSyntheticScene MakeSlidingBoxScene(const SlidingBoxSceneOptions& options) {
  MorphSyntheticScene scene;
  scene.options = options;
  scene.a = scene.RenderAt(0);
  scene.b = scene.RenderAt(1);
  const Eigen::Vector4d &ba = options.box_a, &bb = options.box_b;
  MorphRegion box;
  box.name = "box";
  box.priority = 2;
  box.a.outline = Rectangle(ba[0], ba[1], ba[2], ba[3]);
  box.b.outline = Rectangle(bb[0], bb[1], bb[2], bb[3]);
  MorphRegion background;
  background.name = "background";
  background.priority = 1;
  const double margin = 40, w = options.width, h = options.height;
  const double s = options.background_shift_px;
  background.a.outline = Rectangle(-margin, -margin, w + margin, h + margin);
  background.b.outline = Rectangle(-margin + s, -margin, w + margin + s, h + margin);
  scene.regions.layers = {MorphLayer{"box", {box}, {}}, MorphLayer{"background", {background}, {}}};
  return scene;
}

}  // namespace rayset::morph
