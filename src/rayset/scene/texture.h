#pragma once

#include <memory>

#include "rayset/core/image.h"
#include "rayset/core/ray.h"

namespace rayset::scene {

// Where a surface point is looked up in a texture. Solid (procedural) textures read `position`,
// in metres in the object's own frame: a rectangle's or box face's (s, t, 0) along its edges, a
// sphere's offset from its centre, a mesh's world position. Image textures read `uv` ∈ [0, 1]²
// (v up), which rectangles, box faces, spheres (equirectangular) and meshes with texture
// coordinates provide.
struct TexturePoint {
  Vec3 position = Vec3::Zero();
  Vec2 uv = Vec2::Zero();
};

// The diffuse albedo of a surface, linear RGB in [0, 1]: a constant, a procedural pattern, or an
// image. A small value type; evaluation is a switch, not a virtual call.
class Texture {
 public:
  enum class Kind { kConstant, kChecker, kStripes, kNoise, kImage };

  Texture() = default;
  // Factories; each throws InputError naming the bad value (colours outside [0, 1], sizes that
  // are not positive and finite).
  static Texture Constant(const Vec3& rgb);
  // Cubes of side `cell_m` alternating between `a` and `b`.
  static Texture Checker(const Vec3& a, const Vec3& b, double cell_m);
  // Bands of width period_m / 2 across `axis` (in the object's frame).
  static Texture Stripes(const Vec3& a, const Vec3& b, double period_m, const Vec3& axis);
  // Fractal value noise (octaves of lattice noise, each half the size and half the weight of the
  // previous one) blending `a` and `b`; `feature_m` is the size of the coarsest octave.
  static Texture Noise(const Vec3& a, const Vec3& b, double feature_m, int octaves);
  // An image in linear RGB (3 channels) mapped onto uv ∈ [0, 1]², repeated `repeat` times.
  static Texture Image(ImageF linear_rgb, double repeat = 1.0);

  Kind kind() const { return kind_; }
  Vec3 Evaluate(const TexturePoint& point) const;

 private:
  Kind kind_ = Kind::kConstant;
  Vec3 a_ = Vec3::Constant(0.5);
  Vec3 b_ = Vec3::Constant(0.5);
  double size_m_ = 1;
  Vec3 axis_ = Vec3::UnitX();
  int octaves_ = 1;
  std::shared_ptr<const ImageF> image_;
};

}  // namespace rayset::scene
