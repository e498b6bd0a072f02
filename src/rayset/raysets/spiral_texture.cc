#include "rayset/raysets/spiral_texture.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

// Carlson's duplication stops once every argument lies within this relative distance of their
// mean; the fifth-order series about the mean then errs by about its sixth power (1e-18).
constexpr double kCarlsonTolerance = 1e-3;

}  // namespace

double CarlsonRF(double x, double y, double z) {
  CheckInput(x >= 0 && y >= 0 && z >= 0 && (x > 0) + (y > 0) + (z > 0) >= 2,
             "R_F({}, {}, {}) needs non-negative arguments, at most one zero", x, y, z);
  // Duplication: R_F(x, y, z) = R_F((x + λ)/4, (y + λ)/4, (z + λ)/4), λ = √x√y + √y√z + √z√x.
  for (;;) {
    const double mean = (x + y + z) / 3;
    const double dx = 1 - x / mean, dy = 1 - y / mean, dz = 1 - z / mean;
    if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) < kCarlsonTolerance) {
      // Taylor series about the mean in the elementary symmetric functions E2, E3.
      const double e2 = dx * dy - dz * dz, e3 = dx * dy * dz;
      return (1 - e2 / 10 + e3 / 14 + e2 * e2 / 24 - 3 * e2 * e3 / 44) / std::sqrt(mean);
    }
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * sy + sy * sz + sz * sx;
    x = (x + lambda) / 4;
    y = (y + lambda) / 4;
    z = (z + lambda) / 4;
  }
}

double CarlsonRD(double x, double y, double z) {
  CheckInput(x >= 0 && y >= 0 && x + y > 0 && z > 0,
             "R_D({}, {}, {}) needs x, y >= 0 not both zero and z > 0", x, y, z);
  // Duplication as for R_F, accumulating Σ 4^-i / (√z_i (z_i + λ_i)).
  double sum = 0, scale = 1;
  for (;;) {
    const double mean = (x + y + 3 * z) / 5;
    const double dx = 1 - x / mean, dy = 1 - y / mean, dz = 1 - z / mean;
    if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) < kCarlsonTolerance) {
      const double ea = dx * dy, eb = dz * dz, ec = ea - eb, ed = ea - 6 * eb, ee = ed + ec + ec;
      const double series = 1 + ed * (-3.0 / 14 + 9.0 / 88 * ed - 9.0 / 52 * dz * ee) +
                            dz * (ee / 6 + dz * (-9.0 / 22 * ec + dz * 3.0 / 26 * ea));
      return 3 * sum + scale * series / (mean * std::sqrt(mean));
    }
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * sy + sy * sz + sz * sx;
    sum += scale / (sz * (z + lambda));
    scale /= 4;
    x = (x + lambda) / 4;
    y = (y + lambda) / 4;
    z = (z + lambda) / 4;
  }
}

double EllipticE(double phi_rad, double m) {
  CheckInput(std::isfinite(phi_rad) && std::isfinite(m), "E({}, {}) needs finite arguments",
             phi_rad, m);
  // Periodicity: E(φ + jπ, m) = E(φ, m) + 2j E(π/2, m), reducing φ to [−π/2, π/2].
  const double turns = std::round(phi_rad / kPi);
  const double phi = phi_rad - turns * kPi;
  CheckInput(turns == 0 || m <= 1, "E({}, {}): beyond |φ| = π/2 the parameter m must be <= 1",
             phi_rad, m);
  const double s = std::sin(phi), c = std::cos(phi);
  const double delta2 = 1 - m * s * s;
  CheckInput(delta2 >= 0, "E({}, {}) is not real: m sin²φ = {} > 1", phi_rad, m, m * s * s);
  double value = 0;
  if (s != 0) {
    value = s * CarlsonRF(c * c, delta2, 1) - m / 3 * s * s * s * CarlsonRD(c * c, delta2, 1);
  }
  if (turns != 0) {
    const double complete = CarlsonRF(0, 1 - m, 1) - m / 3 * CarlsonRD(0, 1 - m, 1);
    value += 2 * turns * complete;
  }
  return value;
}

void CheckSpiralK(double k) {
  CheckInput(std::isfinite(k) && k >= kMinSpiralK && k <= kMaxSpiralK,
             "spiral density k = {} must lie in [1/256, 1/4]", k);
}

namespace {

// A texture's k, checked before its direction table is made: each direction holds images.
double TextureSpiralK(double k) {
  CheckSpiralK(k);
  return k;
}

}  // namespace

namespace {

// The closed forms and the direction table take any k down to 1e-4 (where n(k) still fits an
// int, and the table stays under 1 GB); only what builds textures is held to kMinSpiralK.
void CheckClosedFormK(double k) {
  CheckInput(std::isfinite(k) && k >= 1e-4 && k <= kMaxSpiralK,
             "spiral density k = {} must lie in [1e-4, 1/4]", k);
}

}  // namespace

int SpiralSampleCount(double k) {
  CheckClosedFormK(k);
  // Eq. 4-7.
  return int(std::floor(EllipticE(kPi / 2, -1 / (k * k)) / (2 * k * kPi))) + 1;
}

SpiralDirections::SpiralDirections(double k) : k_(k) {
  const int n = SpiralSampleCount(k);
  alpha_rad_.resize(n);
  directions_.resize(n);
  // Eq. 4-8: L(α_q) = q · 2kπ, solved once per sample and tabulated.
  for (int q = 0; q < n; ++q) {
    alpha_rad_[q] = AlphaAtLength(q * spacing_rad());
    directions_[q] = Point(k, alpha_rad_[q]);
  }
}

Vec3 SpiralDirections::Point(double k, double alpha_rad) {
  // Eq. 4-4.
  const double polar = k * alpha_rad;
  return {std::sin(polar) * std::cos(alpha_rad), std::sin(polar) * std::sin(alpha_rad),
          std::cos(polar)};
}

double SpiralDirections::max_alpha_rad() const { return kPi / (2 * k_); }
double SpiralDirections::spacing_rad() const { return 2 * k_ * kPi; }

double SpiralDirections::Length(double alpha_rad) const {
  // Eq. 4-5: |dP/dα|² = k² + sin²(kα), so L(α) = ∫ sqrt(k² + sin²(kθ)) dθ = E(kα, −1/k²).
  return EllipticE(k_ * alpha_rad, -1 / (k_ * k_));
}

double SpiralDirections::AlphaAtLength(double length) const {
  // L is increasing and convex on [0, π/(2k)] (L' = sqrt(k² + sin²(kα)) grows), so Newton steps
  // from the right converge monotonically; bisection guards the bracket.
  double lo = 0, hi = max_alpha_rad();
  if (length <= 0) return 0;
  if (length >= Length(hi)) return hi;
  double alpha = hi;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double residual = Length(alpha) - length;
    if (residual > 0) hi = alpha;
    if (residual < 0) lo = alpha;
    if (std::abs(residual) < 1e-13 * std::max(1.0, length)) break;
    const double slope = std::sqrt(k_ * k_ + std::pow(std::sin(k_ * alpha), 2));
    double next = alpha - residual / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    alpha = next;
  }
  return alpha;
}

void SpiralDirections::Bracket(double alpha_rad, int* below, int* above,
                               double* weight_above) const {
  const int n = count();
  if (alpha_rad <= 0) {
    *below = *above = 0;
    *weight_above = 0;
    return;
  }
  if (alpha_rad >= alpha_rad_[n - 1]) {
    *below = *above = n - 1;
    *weight_above = 0;
    return;
  }
  const int j =
      int(std::upper_bound(alpha_rad_.begin(), alpha_rad_.end(), alpha_rad) - alpha_rad_.begin()) -
      1;
  *below = j;
  *above = j + 1;
  *weight_above = (alpha_rad - alpha_rad_[j]) / (alpha_rad_[j + 1] - alpha_rad_[j]);
}

SpiralDirections::Neighbours SpiralDirections::Nearest4(const Vec3& direction) const {
  const double norm = direction.norm();
  double theta = std::atan2(direction.y(), direction.x());
  if (theta < 0) theta += 2 * kPi;
  const double polar = std::acos(std::clamp(direction.z() / norm, 0.0, 1.0));
  // Eq. 4-14: the turn above the direction.
  const double turn = std::floor((polar - theta * k_) / spacing_rad());
  const double alpha_upper = theta + 2 * kPi * turn;
  const double alpha_lower = alpha_upper + 2 * kPi;
  // Polar angles of the two turns at this yaw; above the pole stands the first sample, below the
  // spiral's end the last.
  const double polar_upper = alpha_upper <= 0 ? 0 : k_ * alpha_upper;
  const double polar_lower = std::min(k_ * alpha_lower, kPi / 2);
  const double across =
      polar_lower > polar_upper
          ? std::clamp((polar - polar_upper) / (polar_lower - polar_upper), 0.0, 1.0)
          : 0.0;
  Neighbours result;
  int below = 0, above = 0;
  double along = 0;
  Bracket(alpha_upper, &below, &above, &along);
  result.sample[0] = below;
  result.sample[1] = above;
  result.weight[0] = float((1 - across) * (1 - along));
  result.weight[1] = float((1 - across) * along);
  Bracket(alpha_lower, &below, &above, &along);
  result.sample[2] = below;
  result.sample[3] = above;
  result.weight[2] = float(across * (1 - along));
  result.weight[3] = float(across * along);
  return result;
}

int SpiralDirections::Nearest(const Vec3& direction) const {
  const Neighbours candidates = Nearest4(direction);
  const Vec3 unit = direction.normalized();
  int best = candidates.sample[0];
  for (int sample : candidates.sample) {
    if (directions_[sample].dot(unit) > directions_[best].dot(unit)) best = sample;
  }
  return best;
}

AdaptiveScale AdaptiveScaleFor(const Vec3& direction) {
  const Vec3 d = direction.normalized();
  const double x = d.x(), y = d.y(), z = std::max(d.z(), 0.0);
  const double root = std::sqrt(z * z + x * x * y * y);
  if (root == 0) return {0, 0};
  // Eq. 4-9.
  const double common = std::sqrt(z / root);
  return {common * std::sqrt(std::max(0.0, 1 - x * x)),
          common * std::sqrt(std::max(0.0, 1 - y * y))};
}

double SpiralTextureSampleCountClosedForm(double k, double m_px, double n_px) {
  CheckClosedFormK(k);
  // Eq. 4-11.
  const double root = std::sqrt(1 + k * k);
  return m_px * n_px * root / (4 * k * k * kPi) + m_px * n_px / (4 * kPi) * std::atanh(1 / root);
}

double TwoPlaneSampleCount(double k, double m_px, double n_px) {
  CheckClosedFormK(k);
  // Eq. 4-12.
  return m_px * n_px / (4 * k * k);
}

double SampleRatioClosedForm(double k) {
  CheckClosedFormK(k);
  // Eq. 4-13.
  const double root = std::sqrt(1 + k * k);
  return kPi / (root + k * k * std::atanh(1 / root));
}

SpiralTexture::SpiralTexture(const ParametricPlane& rectangle, int width_px, int height_px,
                             double k)
    : rectangle_(rectangle),
      width_px_(width_px),
      height_px_(height_px),
      directions_(TextureSpiralK(k)) {
  rectangle_.Check("spiral texture rectangle");
  const double ua = rectangle_.a_axis.norm(), ub = rectangle_.b_axis.norm();
  CheckInput(std::abs(rectangle_.a_axis.dot(rectangle_.b_axis)) <= 1e-9 * ua * ub,
             "spiral texture rectangle: edges must be orthogonal (cosine {})",
             rectangle_.a_axis.dot(rectangle_.b_axis) / (ua * ub));
  CheckInput(width_px > 0 && height_px > 0 && width_px <= kMaxSpiralTextureSide &&
                 height_px <= kMaxSpiralTextureSide,
             "spiral texture resolution {}x{} must lie in [1, {}]", width_px, height_px,
             kMaxSpiralTextureSide);
  world_from_local_.col(0) = rectangle_.a_axis / ua;
  world_from_local_.col(1) = rectangle_.b_axis / ub;
  world_from_local_.col(2) = rectangle_.normal();
  const int n = directions_.count();
  image_width_.resize(n);
  image_height_.resize(n);
  for (int q = 0; q < n; ++q) {
    const AdaptiveScale scale = AdaptiveScaleFor(directions_.direction(q));
    image_width_[q] = std::max(1, int(std::ceil(scale.x * width_px - 1e-9)));
    image_height_[q] = std::max(1, int(std::ceil(scale.y * height_px - 1e-9)));
  }
  lattice_ = Lattice(
      {{"u", width_px, 0.5, 1, false}, {"v", height_px, 0.5, 1, false}, {"l", n, 0, 1, false}});
}

SpiralTexture SpiralTexture::FromJson(const nlohmann::json& json) {
  const double width = ReadNumber(json, "width_px", kType);
  const double height = ReadNumber(json, "height_px", kType);
  CheckInput(width == std::floor(width) && height == std::floor(height) && width < 1 << 20 &&
                 height < 1 << 20,
             "spiral_texture: resolution {}x{} must be whole numbers of pixels", width, height);
  return SpiralTexture(ParametricPlane::FromJson(ReadObject(json, "rectangle", kType), kType),
                       int(width), int(height), ReadNumber(json, "k", kType));
}

Taxonomy SpiralTexture::ClassTaxonomy() {
  return {3, true, {"spiral texture"}, {ReconstructionFamily::kTextureMapping}, {"backward"}};
}

std::int64_t SpiralTexture::SampleCount() const {
  std::int64_t total = 0;
  for (int q = 0; q < directions_.count(); ++q)
    total += std::int64_t(image_width_[q]) * image_height_[q];
  return total;
}

bool SpiralTexture::Contains(const Params& u) const {
  const double l = std::round(u[2]);
  if (l != u[2] || l < 0 || l >= directions_.count()) return false;
  const int q = int(l);
  return u[0] >= 0 && u[1] >= 0 && u[0] < image_width_[q] && u[1] < image_height_[q];
}

Ray SpiralTexture::Support(const Params& u) const {
  // Eq. 4-10, with l in units of the spacing 2kπ along the spiral.
  const double alpha = directions_.AlphaAtLength(u[2] * directions_.spacing_rad());
  const Vec3 local = SpiralDirections::Point(directions_.k(), alpha);
  const AdaptiveScale scale = AdaptiveScaleFor(local);
  const double x_px = u[0] / scale.x, y_px = u[1] / scale.y;
  return Ray(rectangle_.At(x_px / width_px_, y_px / height_px_), world_from_local_ * local);
}

std::optional<Params> SpiralTexture::Reverse(const Ray& ray) const {
  const Vec3 local = ToLocalDirection(ray.direction).normalized();
  if (local.z() <= 0) return std::nullopt;
  double theta = std::atan2(local.y(), local.x());
  if (theta < 0) theta += 2 * std::numbers::pi;
  const double polar = std::acos(std::min(1.0, local.z()));
  const double k = directions_.k();
  // The direction lies on the spiral when its polar angle is k(θ + 2πt) for a whole turn t.
  const double turn = std::round((polar - k * theta) / directions_.spacing_rad());
  const double alpha =
      std::clamp(theta + 2 * std::numbers::pi * turn, 0.0, directions_.max_alpha_rad());
  if (local.dot(SpiralDirections::Point(k, alpha)) < std::cos(kReverseAngleTolerance_rad))
    return std::nullopt;
  const std::optional<ParametricPlane::Hit> hit = rectangle_.Intersect(ray.origin, ray.direction);
  if (!hit) return std::nullopt;
  const AdaptiveScale scale = AdaptiveScaleFor(local);
  Params u(3);
  u << hit->a * width_px_ * scale.x, hit->b * height_px_ * scale.y,
      directions_.Length(alpha) / directions_.spacing_rad();
  return u;
}

nlohmann::json SpiralTexture::ToJson() const {
  return {{"type", kType},
          {"rectangle", rectangle_.ToJson()},
          {"width_px", width_px_},
          {"height_px", height_px_},
          {"k", directions_.k()}};
}

}  // namespace rayset::raysets
