#include "rayset/raysets/occm.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/core/srgb.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

double WrapAngle(double alpha_rad) {
  const double wrapped = std::fmod(alpha_rad, 2 * kPi);
  return wrapped < 0 ? wrapped + 2 * kPi : wrapped;
}

}  // namespace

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

void Occm::set_sample(int i, int j, int k, const float linear_rgb[3], double depth_m) {
  // Eq. 4-2 over the ray's chord; black where nothing was hit.
  const std::uint16_t code =
      QuantizeDepth(depth_m, rayset_.ChordLength(rayset_.Radius(i)), depth_bits_);
  std::uint8_t* rgb = color_column(i, j) + 3 * k;
  for (int ch = 0; ch < 3; ++ch) rgb[ch] = code == 0 ? 0 : LinearToSrgb8(linear_rgb[ch]);
  set_depth_code(i, j, k, code);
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
  ParallelFor(0, std::int64_t(count) * size.mosaics, [&](std::int64_t column) {
    const int i = int(column % size.mosaics), local_j = int(column / size.mosaics);
    const int j = slab.first_angle() + local_j;
    for (int k = 0; k < size.rows; ++k) {
      const std::int64_t index =
          i + std::int64_t(size.mosaics) * (local_j + std::int64_t(count) * k);
      set_sample(i, j, k, color.at(index), depth.at(index)[0]);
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

}  // namespace rayset::raysets
