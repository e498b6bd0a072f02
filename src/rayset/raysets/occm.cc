#include "rayset/raysets/occm.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/core/parallel.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

// The frame of a cylinder with the given axis: z along the axis, x along the world axis least
// aligned with it projected off the axis, so the choice is deterministic.
Mat3 FrameFromAxis(const Vec3& axis) {
  const Vec3 z = axis.normalized();
  Vec3 helper = Vec3::UnitX();
  if (std::abs(z.x()) > std::abs(z.y()) || std::abs(z.x()) > std::abs(z.z())) {
    helper = std::abs(z.y()) < std::abs(z.z()) ? Vec3::UnitY() : Vec3::UnitZ();
  }
  const Vec3 x = (helper - helper.dot(z) * z).normalized();
  Mat3 frame;
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  return frame;
}

struct Circle {
  Vec2 center = Vec2::Zero();
  double radius = 0;
  bool Contains(const Vec2& p, double tolerance) const {
    return (p - center).norm() <= radius + tolerance;
  }
};

Circle CircleOfTwo(const Vec2& a, const Vec2& b) { return {(a + b) / 2, (a - b).norm() / 2}; }

Circle CircleOfThree(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, ac = c - a;
  const double det = 2 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(det) <= 1e-14 * ab.squaredNorm() * ac.squaredNorm() + 1e-300) {
    // Collinear: the circle on the two points farthest apart.
    Circle best = CircleOfTwo(a, b);
    for (const Circle& other : {CircleOfTwo(a, c), CircleOfTwo(b, c)})
      if (other.radius > best.radius) best = other;
    return best;
  }
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
  const Vec2 offset((ac.y() * ab2 - ab.y() * ac2) / det, (ab.x() * ac2 - ac.x() * ab2) / det);
  return {a + offset, offset.norm()};
}

// Welzl's smallest enclosing circle, in its iterative form (expected linear time after a
// shuffle with a fixed seed, so the result is deterministic).
Circle SmallestEnclosingCircle(std::vector<Vec2> points) {
  std::mt19937 random(12345);
  std::shuffle(points.begin(), points.end(), random);
  double scale = 0;
  for (const Vec2& p : points) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double tolerance = 1e-12 * std::max(scale, 1e-300);
  Circle circle{points[0], 0};
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (circle.Contains(points[i], tolerance)) continue;
    circle = {points[i], 0};
    for (std::size_t j = 0; j < i; ++j) {
      if (circle.Contains(points[j], tolerance)) continue;
      circle = CircleOfTwo(points[i], points[j]);
      for (std::size_t k = 0; k < j; ++k) {
        if (!circle.Contains(points[k], tolerance))
          circle = CircleOfThree(points[i], points[j], points[k]);
      }
    }
  }
  return circle;
}

// Exact 8-bit sRGB encoding of linear [0, 1] values, as core's LinearToSrgb8 computes it: the
// code is the number of decision boundaries (the linear values of codes c + 1/2) below v.
class SrgbEncoder {
 public:
  SrgbEncoder() {
    for (int c = 0; c < 255; ++c) {
      const double s = (c + 0.5) / 255.0;
      boundaries_[c] = float(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
    }
  }
  std::uint8_t operator()(float v) const {
    return std::uint8_t(std::upper_bound(boundaries_.begin(), boundaries_.end(), v) -
                        boundaries_.begin());
  }

 private:
  std::array<float, 255> boundaries_;
};

const SrgbEncoder& Srgb() {
  static const SrgbEncoder encoder;
  return encoder;
}

// Stores one sample: black and code 0 where nothing was hit (Eq. 4-2).
void StoreSample(const SrgbEncoder& srgb, const float* linear, double depth_m, double chord_m,
                 int bits, std::uint8_t* rgb, std::uint16_t* code) {
  *code = QuantizeDepth(depth_m, chord_m, bits);
  for (int ch = 0; ch < 3; ++ch) rgb[ch] = *code == 0 ? 0 : srgb(linear[ch]);
}

double WrapAngle(double alpha_rad) {
  const double wrapped = std::fmod(alpha_rad, 2 * kPi);
  return wrapped < 0 ? wrapped + 2 * kPi : wrapped;
}

}  // namespace

std::uint8_t LinearToSrgbCode(float linear) { return Srgb()(linear); }

void OccmCylinder::Check() const {
  CheckInput(std::isfinite(radius_m) && radius_m > 0, "OCCM cylinder radius {} is not positive",
             radius_m);
  CheckInput(std::isfinite(height_m) && height_m > 0, "OCCM cylinder height {} is not positive",
             height_m);
  RigidFromMatrix(world_from_cylinder.matrix(), "OCCM cylinder frame");
}

OccmCylinder BoundingCylinder(const std::vector<Vec3>& points_world, const Vec3& axis_world,
                              double margin) {
  CheckInput(!points_world.empty(), "the object has no points to bound");
  CheckInput(axis_world.allFinite() && axis_world.norm() > 0, "the cylinder axis is zero");
  CheckInput(std::isfinite(margin) && margin >= 0, "cylinder margin {} is negative", margin);
  const Mat3 frame = FrameFromAxis(axis_world);
  std::vector<Vec2> projected;
  projected.reserve(points_world.size());
  double z_min = INFINITY, z_max = -INFINITY;
  for (const Vec3& p : points_world) {
    CheckInput(p.allFinite(), "the object has a point that is not finite");
    const Vec3 local = frame.transpose() * p;
    projected.emplace_back(local.x(), local.y());
    z_min = std::min(z_min, local.z());
    z_max = std::max(z_max, local.z());
  }
  const Circle circle = SmallestEnclosingCircle(std::move(projected));
  const double scale = std::max({circle.radius, z_max - z_min, 1e-300});
  CheckInput(circle.radius > 1e-9 * scale && z_max - z_min > 1e-9 * scale,
             "the object is flat (radius {} m, height {} m): it has no bounding cylinder",
             circle.radius, z_max - z_min);
  OccmCylinder cylinder;
  cylinder.world_from_cylinder.linear() = frame;
  cylinder.world_from_cylinder.translation() =
      frame * Vec3(circle.center.x(), circle.center.y(), (z_min + z_max) / 2);
  cylinder.radius_m = circle.radius * (1 + margin);
  cylinder.height_m = (z_max - z_min) * (1 + margin);
  return cylinder;
}

void OccmSamplingOptions::Check() const {
  CheckInput(mosaics >= 0, "number of mosaics {} is negative", mosaics);
  CheckInput(rows >= 0, "number of rows {} is negative", rows);
  CheckInput(angles >= 0, "number of angles {} is negative", angles);
  CheckInput(resolution >= 2, "OCCM resolution {} is below 2", resolution);
}

OccmSize DeriveOccmSize(const OccmCylinder& cylinder, const OccmSamplingOptions& options) {
  cylinder.Check();
  options.Check();
  // Section 4.1.2: N / V = diameter / height.
  const double ratio = 2 * cylinder.radius_m / cylinder.height_m;
  OccmSize size{options.mosaics, options.angles, options.rows};
  if (size.mosaics == 0 && size.rows == 0) {
    if (ratio >= 1) {
      size.mosaics = options.resolution;
    } else {
      size.rows = options.resolution;
    }
  }
  if (size.mosaics == 0) size.mosaics = std::max(1, int(std::lround(size.rows * ratio)));
  if (size.rows == 0) size.rows = std::max(1, int(std::lround(size.mosaics / ratio)));
  if (size.angles == 0) size.angles = std::max(2, 2 * int(std::lround(kPi * size.mosaics / 2)));
  return size;
}

OccmRayset::OccmRayset(const OccmCylinder& cylinder, const OccmSize& size)
    : OccmRayset(cylinder, size, 0, size.angles) {}

OccmRayset::OccmRayset(const OccmCylinder& cylinder, const OccmSize& size, int first_angle,
                       int count)
    : cylinder_(cylinder), size_(size), first_angle_(first_angle) {
  cylinder_.Check();
  CheckInput(size.mosaics >= 1 && size.angles >= 1 && size.rows >= 1,
             "OCCM size {} mosaics x {} angles x {} rows needs at least one of each", size.mosaics,
             size.angles, size.rows);
  CheckInput(first_angle >= 0 && count >= 1 && first_angle + count <= size.angles,
             "OCCM angle slab [{}, {}) lies outside [0, {})", first_angle, first_angle + count,
             size.angles);
  const double radius = cylinder_.radius_m;
  const double angle_step = 2 * kPi / size.angles;
  lattice_ = Lattice({
      {"r", size.mosaics, -radius + radius / size.mosaics, 2 * radius / size.mosaics, false},
      {"alpha", count, first_angle * angle_step, angle_step, count == size.angles},
      {"v", size.rows, cylinder_.height_m / 2 - row_step_m() / 2, -row_step_m(), false},
  });
}

OccmRayset OccmRayset::AngleSlab(int first_angle, int count) const {
  return OccmRayset(cylinder_, size_, first_angle, count);
}

double OccmRayset::angle_step_rad() const { return 2 * kPi / size_.angles; }

double OccmRayset::ChordLength(double r) const {
  const double radius = cylinder_.radius_m;
  return 2 * std::sqrt(std::max(0.0, radius * radius - r * r));
}

Ray OccmRayset::Support(const Params& u) const {
  CheckInput(u.size() == 3, "OCCM parameters have 3 components, not {}", u.size());
  const double r = u[0], alpha = u[1], v = u[2];
  const double radius = cylinder_.radius_m;
  // Eq. 4-1, in the cylinder's frame (O at its origin).
  const double start_angle = alpha + std::acos(std::clamp(r / radius, -1.0, 1.0));
  const Vec3 start(radius * std::cos(start_angle), radius * std::sin(start_angle), v);
  const double theta = alpha - kPi / 2;
  const Vec3 direction(std::cos(theta), std::sin(theta), 0);
  return Ray(cylinder_.world_from_cylinder * start,
             cylinder_.world_from_cylinder.linear() * direction);
}

std::optional<Params> OccmRayset::Reverse(const Ray& ray) const {
  const Vec3 p = cylinder_.world_from_cylinder.inverse() * ray.origin;
  const Vec3 d = cylinder_.world_from_cylinder.linear().transpose() * ray.direction;
  if (std::abs(d.z()) > 1e-9 * d.norm()) return std::nullopt;
  // Eq. 4-3 with O' = 0: |r|² = |P'|² − (P' · d')² / |d'|², signed by the side of O.
  const Vec2 p2(p.x(), p.y()), d2(d.x(), d.y());
  const double along = p2.dot(d2);
  const double magnitude =
      std::sqrt(std::max(0.0, p2.squaredNorm() - along * along / d2.squaredNorm()));
  const bool positive = d2.x() * (0 - p2.y()) <= d2.y() * (0 - p2.x());
  const double r = positive ? magnitude : -magnitude;
  const double alpha = WrapAngle(std::atan2(d2.y(), d2.x()) + kPi / 2);
  const double v = p.z();
  if (std::abs(r) > cylinder_.radius_m || std::abs(v) > cylinder_.height_m / 2) return std::nullopt;
  Params u(3);
  u << r, alpha, v;
  return u;
}

Taxonomy OccmRayset::taxonomy() const {
  Taxonomy taxonomy;
  taxonomy.dimension = 3;
  taxonomy.continuous = true;
  taxonomy.classes = {"object centered concentric mosaics"};
  taxonomy.families = {ReconstructionFamily::kDepthWarping};
  taxonomy.techniques = {"backward", "forward"};
  return taxonomy;
}

nlohmann::json OccmRayset::ToJson() const {
  nlohmann::json matrix = nlohmann::json::array();
  const Mat4 m = cylinder_.world_from_cylinder.matrix();
  for (int row = 0; row < 4; ++row) matrix.push_back({m(row, 0), m(row, 1), m(row, 2), m(row, 3)});
  nlohmann::json json = {{"type", type()},
                         {"radius_m", cylinder_.radius_m},
                         {"height_m", cylinder_.height_m},
                         {"world_from_cylinder", matrix},
                         {"mosaics", size_.mosaics},
                         {"angles", size_.angles},
                         {"rows", size_.rows}};
  if (lattice_.axis(1).count != size_.angles) {
    json["first_angle"] = first_angle_;
    json["angle_count"] = lattice_.axis(1).count;
  }
  return json;
}

OccmRayset OccmRayset::FromJson(const nlohmann::json& json) {
  try {
    CheckInput(json.at("type").get<std::string>() == kType, "rayset type '{}' is not 'occm'",
               json.at("type").get<std::string>());
    OccmCylinder cylinder;
    cylinder.radius_m = json.at("radius_m").get<double>();
    cylinder.height_m = json.at("height_m").get<double>();
    const nlohmann::json& rows = json.at("world_from_cylinder");
    CheckInput(rows.is_array() && rows.size() == 4, "world_from_cylinder is not a 4x4 matrix");
    Mat4 matrix;
    for (int row = 0; row < 4; ++row) {
      CheckInput(rows[row].is_array() && rows[row].size() == 4,
                 "world_from_cylinder is not a 4x4 matrix");
      for (int col = 0; col < 4; ++col) matrix(row, col) = rows[row][col].get<double>();
    }
    RigidFromMatrix(matrix, "world_from_cylinder");
    cylinder.world_from_cylinder.matrix() = matrix;
    const OccmSize size{json.at("mosaics").get<int>(), json.at("angles").get<int>(),
                        json.at("rows").get<int>()};
    return OccmRayset(cylinder, size, json.value("first_angle", 0),
                      json.value("angle_count", size.angles));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("OCCM rayset description: {}", e.what()));
  }
}

std::uint16_t QuantizeDepth(double depth_m, double chord_m, int bits) {
  if (!std::isfinite(depth_m)) return 0;
  const double levels = double((1 << bits) - 1);
  const double fraction = std::clamp(depth_m / chord_m, 0.0, 1.0);
  // Eq. 4-2: d = 255 − 254 · depth / (2√(R² − r²)) for 8 bits.
  return std::uint16_t(levels - std::round((levels - 1) * fraction));
}

double DequantizeDepth(std::uint16_t code, double chord_m, int bits) {
  if (code == 0) return INFINITY;
  const double levels = double((1 << bits) - 1);
  return (levels - code) / (levels - 1) * chord_m;
}

Occm::Occm(OccmRayset rayset, int depth_bits)
    : rayset_(std::move(rayset)), depth_bits_(depth_bits) {
  CheckInput(depth_bits == 8 || depth_bits == 16, "OCCM depth has 8 or 16 bits, not {}",
             depth_bits);
  CheckInput(rayset_.lattice().axis(1).count == rayset_.size().angles,
             "an OCCM holds the whole rayset, not an angle slab");
  const std::size_t samples = std::size_t(rayset_.size().samples());
  color_.assign(samples * 3, 0);
  coverage_.assign(samples, 0);
  if (depth_bits == 8) {
    depth8_.assign(samples, 0);
  } else {
    depth16_.assign(samples, 0);
  }
}

void Occm::set_depth_code(int i, int j, int k, std::uint16_t code) {
  if (depth_bits_ == 8) {
    depth8_column(i, j)[k] = std::uint8_t(code);
  } else {
    depth16_column(i, j)[k] = code;
  }
  coverage_[ColumnOffset(i, j) + k] = code == 0 ? 0 : 255;
}

void Occm::set_coverage(int i, int j, int k, std::uint8_t coverage) {
  const bool hit = depth_code(i, j, k) != 0;
  CheckInput(hit == (coverage != 0), "OCCM sample ({}, {}, {}): coverage {} on a {}", i, j, k,
             coverage, hit ? "hit" : "miss");
  coverage_[ColumnOffset(i, j) + k] = coverage;
}

void Occm::StoreSamples(const OccmRayset& slab, const AttributeStore& samples) {
  const OccmSize& size = rayset_.size();
  CheckInput(slab.size().mosaics == size.mosaics && slab.size().angles == size.angles &&
                 slab.size().rows == size.rows &&
                 slab.cylinder().radius_m == rayset_.cylinder().radius_m &&
                 slab.cylinder().height_m == rayset_.cylinder().height_m,
             "the sampled rayset is not a slab of this OCCM");
  CheckInput(samples.num_samples() == slab.lattice().size(),
             "{} samples were given for a slab of {}", samples.num_samples(),
             slab.lattice().size());
  const AttributeChannel& color = samples.Get(channel::kColor);
  const AttributeChannel& depth = samples.Get(channel::kDepth);
  CheckInput(color.components == 3 && depth.components == 1,
             "OCCM samples need 3 colour and 1 depth component");
  const int count = slab.lattice().axis(1).count;
  const SrgbEncoder& srgb = Srgb();
  ParallelFor(0, std::int64_t(count) * size.mosaics, [&](std::int64_t column) {
    const int i = int(column % size.mosaics), local_j = int(column / size.mosaics);
    const int j = slab.first_angle() + local_j;
    const double chord = rayset_.ChordLength(rayset_.Radius(i));
    std::uint8_t* rgb = color_column(i, j);
    for (int k = 0; k < size.rows; ++k) {
      const std::int64_t index =
          i + std::int64_t(size.mosaics) * (local_j + std::int64_t(count) * k);
      std::uint16_t code = 0;
      StoreSample(srgb, color.at(index), depth.at(index)[0], chord, depth_bits_, rgb + 3 * k,
                  &code);
      set_depth_code(i, j, k, code);
    }
  });
}

ImageU8 Occm::MosaicColor(int i) const {
  const OccmSize& size = rayset_.size();
  CheckInput(i >= 0 && i < size.mosaics, "mosaic {} outside [0, {})", i, size.mosaics);
  ImageU8 image(size.angles, size.rows, 3);
  for (int j = 0; j < size.angles; ++j) {
    const std::uint8_t* column = color_column(i, j);
    for (int k = 0; k < size.rows; ++k) std::memcpy(image.pixel(j, k), column + 3 * k, 3);
  }
  return image;
}

ImageU16 Occm::MosaicDepth(int i) const {
  const OccmSize& size = rayset_.size();
  CheckInput(i >= 0 && i < size.mosaics, "mosaic {} outside [0, {})", i, size.mosaics);
  ImageU16 image(size.angles, size.rows, 1);
  for (int j = 0; j < size.angles; ++j)
    for (int k = 0; k < size.rows; ++k) image.at(j, k) = depth_code(i, j, k);
  return image;
}

Ray DepthParallelRay(const OccmRayset& rayset, int j, int c, int k, double plane_distance_m) {
  const OccmSize& size = rayset.size();
  const double alpha = rayset.Angle(j), r = rayset.Radius(size.mosaics - 1 - c);
  const Vec3 direction(std::sin(alpha), -std::cos(alpha), 0);  // θ = α − π/2
  const Vec3 origin = -plane_distance_m * direction +
                      r * Vec3(std::cos(alpha), std::sin(alpha), 0) + Vec3(0, 0, rayset.Height(k));
  const Isometry3& world_from_cylinder = rayset.cylinder().world_from_cylinder;
  return Ray(world_from_cylinder * origin, world_from_cylinder.linear() * direction);
}

Occm OccmFromDepthParallelImages(const OccmRayset& rayset,
                                 const std::vector<DepthParallelImage>& images, int depth_bits) {
  const OccmSize& size = rayset.size();
  CheckInput(int(images.size()) == size.angles, "{} depth parallel images for {} angles",
             images.size(), size.angles);
  const double radius = rayset.cylinder().radius_m;
  for (std::size_t j = 0; j < images.size(); ++j) {
    const DepthParallelImage& image = images[j];
    CheckInput(image.color.width() == size.mosaics && image.color.height() == size.rows &&
                   image.color.channels() == 3 && image.depth.width() == size.mosaics &&
                   image.depth.height() == size.rows && image.depth.channels() == 1,
               "depth parallel image {} is not {}x{} RGB + depth", j, size.mosaics, size.rows);
    CheckInput(image.plane_distance_m >= radius,
               "depth parallel image {}: image plane {} m from the axis lies inside the cylinder "
               "of radius {} m",
               j, image.plane_distance_m, radius);
  }
  Occm occm(rayset, depth_bits);
  const SrgbEncoder& srgb = Srgb();
  const double tolerance = 1e-6 * radius;
  bool outside = false;
  ParallelFor(0, size.angles, [&](std::int64_t j) {
    const DepthParallelImage& image = images[j];
    for (int c = 0; c < size.mosaics; ++c) {
      // Column c of the image is mosaic i's column j (image x runs against r).
      const int i = size.mosaics - 1 - c;
      const double chord = rayset.ChordLength(rayset.Radius(i));
      // Section 4.1.2: move the depth origin from the image plane to the cylinder.
      const double plane_to_cylinder = image.plane_distance_m - chord / 2;
      std::uint8_t* rgb = occm.color_column(i, int(j));
      for (int k = 0; k < size.rows; ++k) {
        double depth = double(image.depth.at(c, k)) - plane_to_cylinder;
        if (depth < -tolerance) outside = true;
        if (depth > chord + tolerance) depth = INFINITY;
        std::uint16_t code = 0;
        StoreSample(srgb, image.color.pixel(c, k), depth, chord, depth_bits, rgb + 3 * k, &code);
        occm.set_depth_code(i, int(j), k, code);
      }
    }
  });
  CheckInput(!outside,
             "a depth parallel image sees something between its image plane and the bounding "
             "cylinder: the object does not fit in the cylinder");
  return occm;
}

}  // namespace rayset::raysets
