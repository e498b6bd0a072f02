#include "rayset/scene/texture.h"

#include <cmath>
#include <cstdint>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

void CheckColor(const Vec3& rgb, const char* what) {
  CheckInput(rgb.allFinite() && rgb.minCoeff() >= 0 && rgb.maxCoeff() <= 1,
             "{} colour ({}, {}, {}) must lie in [0, 1]", what, rgb.x(), rgb.y(), rgb.z());
}

void CheckSize(double size_m, const char* what) {
  CheckInput(std::isfinite(size_m) && size_m > 0, "{} {} must be positive", what, size_m);
}

// A hash of an integer lattice point to [0, 1) (a 64-bit mix, as in SplitMix64).
double LatticeValue(std::int64_t x, std::int64_t y, std::int64_t z) {
  std::uint64_t h = std::uint64_t(x) * 0x9E3779B97F4A7C15ull ^
                    std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
                    std::uint64_t(z) * 0x165667B19E3779F9ull;
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return double(h >> 11) * 0x1.0p-53;
}

// Value noise: trilinear interpolation of lattice values with a smoothstep fade.
double ValueNoise(const Vec3& p) {
  const Vec3 cell = p.array().floor();
  const Vec3 f = p - cell;
  const Vec3 w = f.array() * f.array() * (3.0 - 2.0 * f.array());
  const auto x0 = std::int64_t(cell.x()), y0 = std::int64_t(cell.y()), z0 = std::int64_t(cell.z());
  double value = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = corner >> 2;
    const double weight =
        (dx ? w.x() : 1 - w.x()) * (dy ? w.y() : 1 - w.y()) * (dz ? w.z() : 1 - w.z());
    value += weight * LatticeValue(x0 + dx, y0 + dy, z0 + dz);
  }
  return value;
}

}  // namespace

Texture Texture::Constant(const Vec3& rgb) {
  CheckColor(rgb, "constant texture");
  Texture texture;
  texture.kind_ = Kind::kConstant;
  texture.a_ = texture.b_ = rgb;
  return texture;
}

Texture Texture::Checker(const Vec3& a, const Vec3& b, double cell_m) {
  CheckColor(a, "checker");
  CheckColor(b, "checker");
  CheckSize(cell_m, "checker cell size");
  Texture texture;
  texture.kind_ = Kind::kChecker;
  texture.a_ = a;
  texture.b_ = b;
  texture.size_m_ = cell_m;
  return texture;
}

Texture Texture::Stripes(const Vec3& a, const Vec3& b, double period_m, const Vec3& axis) {
  CheckColor(a, "stripes");
  CheckColor(b, "stripes");
  CheckSize(period_m, "stripe period");
  CheckInput(axis.allFinite() && axis.norm() > 0, "stripe axis must be a non-zero vector");
  Texture texture;
  texture.kind_ = Kind::kStripes;
  texture.a_ = a;
  texture.b_ = b;
  texture.size_m_ = period_m;
  texture.axis_ = axis.normalized();
  return texture;
}

Texture Texture::Noise(const Vec3& a, const Vec3& b, double feature_m, int octaves) {
  CheckColor(a, "noise");
  CheckColor(b, "noise");
  CheckSize(feature_m, "noise feature size");
  CheckInput(octaves >= 1 && octaves <= 16, "noise octaves {} must lie in [1, 16]", octaves);
  Texture texture;
  texture.kind_ = Kind::kNoise;
  texture.a_ = a;
  texture.b_ = b;
  texture.size_m_ = feature_m;
  texture.octaves_ = octaves;
  return texture;
}

Texture Texture::Image(ImageF linear_rgb, double repeat) {
  CheckInput(!linear_rgb.empty() && linear_rgb.channels() == 3,
             "image texture must be a non-empty RGB image, not {}x{} with {} channels",
             linear_rgb.width(), linear_rgb.height(), linear_rgb.channels());
  CheckSize(repeat, "image texture repeat");
  Texture texture;
  texture.kind_ = Kind::kImage;
  texture.size_m_ = repeat;
  texture.image_ = std::make_shared<const ImageF>(std::move(linear_rgb));
  return texture;
}

Vec3 Texture::Evaluate(const TexturePoint& point) const {
  switch (kind_) {
    case Kind::kConstant:
      return a_;
    case Kind::kChecker: {
      const Vec3 cell = (point.position / size_m_).array().floor();
      const auto parity = std::int64_t(cell.x()) + std::int64_t(cell.y()) + std::int64_t(cell.z());
      return (parity & 1) ? b_ : a_;
    }
    case Kind::kStripes: {
      const double phase = point.position.dot(axis_) / size_m_;
      return phase - std::floor(phase) < 0.5 ? a_ : b_;
    }
    case Kind::kNoise: {
      double sum = 0, weight = 1, total = 0;
      Vec3 p = point.position / size_m_;
      for (int octave = 0; octave < octaves_; ++octave) {
        sum += weight * ValueNoise(p);
        total += weight;
        weight *= 0.5;
        p *= 2.0;
      }
      const double t = sum / total;
      return a_ + t * (b_ - a_);
    }
    case Kind::kImage: {
      const double u = point.uv.x() * size_m_, v = point.uv.y() * size_m_;
      const double fu = u - std::floor(u), fv = v - std::floor(v);
      float rgb[3];
      image_->SampleBilinear(fu * image_->width(), (1 - fv) * image_->height(), rgb);
      return {rgb[0], rgb[1], rgb[2]};
    }
  }
  return a_;
}

}  // namespace rayset::scene
