#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/rayset.h"
#include "rayset/raysets/geometry.h"

namespace rayset::raysets {

// Eq. 4-6: the incomplete elliptic integral of the second kind,
//   E(φ, m) = ∫_0^φ sqrt(1 − m sin²θ) dθ,
// by Carlson's symmetric forms, E = s R_F(c², 1 − m s², 1) − (m/3) s³ R_D(c², 1 − m s², 1) with
// s = sin φ, c = cos φ, on [−π/2, π/2], and E(φ + jπ, m) = E(φ, m) + 2j E(π/2, m) beyond.
// Throws InputError outside the real domain: m sin²φ > 1, or m > 1 with |φ| > π/2.
double EllipticE(double phi_rad, double m);

// Carlson's symmetric integrals R_F(x, y, z) (x, y, z ≥ 0, at most one zero) and R_D(x, y, z)
// (x, y ≥ 0, not both zero; z > 0), by duplication to a relative error below 1e-14.
double CarlsonRF(double x, double y, double z);
double CarlsonRD(double x, double y, double z);

// The spiral's density parameter k lies in [kMinSpiralK, kMaxSpiralK]: at k = 1/4 one turn
// covers the hemisphere; the thesis uses 1/32 to 1/16. The directions grow as about 1/(2πk²)
// (Eq. 4-7), each with images of its own: k = 1/256 gives 10,431 of them, the most a texture
// may ask for.
inline constexpr double kMinSpiralK = 1.0 / 256;
inline constexpr double kMaxSpiralK = 0.25;
// A spiral texture's rectangle is at most this many pixels a side (each direction's image is at
// most as large again in each dimension).
inline constexpr int kMaxSpiralTextureSide = 8192;
// Throws InputError naming the value and the bounds unless kMinSpiralK <= k <= kMaxSpiralK.
void CheckSpiralK(double k);

// Eq. 4-7: n(k) = floor(E(π/2, −1/k²) / (2kπ)) + 1 directions sample the hemisphere.
int SpiralSampleCount(double k);

// Uniform sampling of the hemisphere z >= 0 by points spaced 2kπ apart along the spiral of
// Eq. 4-4, which starts at the pole (0, 0, 1) and winds down to the equator with a pitch of 2kπ.
// A direction's yaw is α and its polar angle (the thesis's pitch, measured from +z) is kα.
class SpiralDirections {
 public:
  // Tabulates the spiral parameter of every sample (Eq. 4-8). Throws InputError for k outside
  // [1e-4, 1/4].
  explicit SpiralDirections(double k);

  // Eq. 4-4: the point of the spiral with parameter α.
  static Vec3 Point(double k, double alpha_rad);

  double k() const { return k_; }
  // n(k) of Eq. 4-7.
  int count() const { return int(alpha_rad_.size()); }
  // The parameter range [0, π/(2k)] that covers the hemisphere.
  double max_alpha_rad() const;
  // Spacing of the samples along the spiral and of its turns: 2kπ.
  double spacing_rad() const;

  // Eq. 4-5: L(α) = E(kα, −1/k²), the arc length of the spiral from the pole.
  double Length(double alpha_rad) const;
  // L⁻¹: the parameter at arc length `length` ∈ [0, L(π/(2k))], by safeguarded Newton steps.
  double AlphaAtLength(double length) const;

  // Eq. 4-8, tabulated: the parameter α_q with L(α_q) = q · 2kπ, and its direction.
  double alpha_rad(int q) const { return alpha_rad_[q]; }
  const Vec3& direction(int q) const { return directions_[q]; }

  // The four samples around a direction (in the texture's frame, z >= 0; directions below the
  // equator are treated as on it) and interpolation weights summing to 1. Eq. 4-14 gives the
  // turn t just above the direction; on turns t and t + 1 the table brackets the parameters
  // α = θ + 2πt and θ + 2π(t + 1) (θ ∈ [0, 2π) the yaw). Weights are linear in α along a turn and
  // in the polar angle across turns. Where a turn lies above the pole or beyond the spiral's
  // end, the first or last sample stands in for it.
  struct Neighbours {
    std::array<int, 4> sample{};
    std::array<float, 4> weight{};
  };
  Neighbours Nearest4(const Vec3& direction) const;
  // The one of the four samples of Nearest4 closest in angle to `direction`.
  int Nearest(const Vec3& direction) const;

 private:
  // Brackets α in the table: the samples below and above and the weight of the one above.
  void Bracket(double alpha_rad, int* below, int* above, double* weight_above) const;

  double k_ = 0;
  std::vector<double> alpha_rad_;
  std::vector<Vec3> directions_;
};

// Eq. 4-9: the scaling factors of the texture resolution for a viewing direction (x, y, z) in the
// texture's frame (z >= 0): R_x = sqrt(z / sqrt(z² + x²y²)) sqrt(1 − x²), and R_y likewise with
// sqrt(1 − y²). They satisfy R_x R_y = z (samples in proportion to the projected area) and
// R_x = 1 ⇔ x = 0, R_y = 1 ⇔ y = 0.
struct AdaptiveScale {
  double x = 1;
  double y = 1;
};
AdaptiveScale AdaptiveScaleFor(const Vec3& direction);

// Eq. 4-11: samples of a spiral texture sampled M × N in the perpendicular direction,
// m = MN sqrt(1 + k²) / (4k²π) + MN / (4π) artanh(1 / sqrt(1 + k²)).
double SpiralTextureSampleCountClosedForm(double k, double m_px, double n_px);
// Eq. 4-12: a two-plane light slab with one plane at infinity at the same density, m' = MN/(4k²).
double TwoPlaneSampleCount(double k, double m_px, double n_px);
// Eq. 4-13: h = m'/m = π / (sqrt(1 + k²) + k² artanh(1 / sqrt(1 + k²))).
double SampleRatioClosedForm(double k);

// One spiral texture's rays (Eq. 4-10): for every direction sample l of the spiral a parallel
// projected image of the support rectangle, at R_x M × R_y N pixels (Eq. 4-9):
//   S_x(u, v, l) = u / R_x,  S_y = v / R_y,  S_z = 0,  S_θ = L⁻¹(l) mod 2π,  S_φ = k L⁻¹(l),
// with u, v in pixels of image l (centres at i + 0.5) and positions in pixels of the
// perpendicular M × N image; l is the arc length in units of the spacing 2kπ, so sample q sits at
// l = q. S_φ is the polar angle from the rectangle's normal (the θ, φ of Eq. 3-5 in the
// rectangle's frame are L⁻¹(l) and π/2 − k L⁻¹(l)). Rays leave the rectangle towards the side its
// normal points to: they are the light the texture sends towards a viewer on that side.
//
// The support rectangle is origin + a · a_axis + b · b_axis for a, b ∈ [0, 1]; its frame has x
// along a_axis, y along b_axis, z = a_axis × b_axis.
//
// The parameter domain is not a product: image l is ceil(R_x M) × ceil(R_y N). lattice() is the
// bounding lattice M × N × n (u fastest); SampleCount() and Contains() give the samples that
// belong to the texture, and ImageWidth/ImageHeight each direction's size.
//
// Reverse mapping: free space. A ray maps to the rectangle point its line crosses and the
// spiral parameter of its direction, when that direction lies on the spiral within
// kReverseAngleTolerance_rad; any other direction has no parameters here.
class SpiralTexture final : public Rayset {
 public:
  static constexpr const char* kType = "spiral_texture";

  // Throws InputError when the axes are not finite, orthogonal and non-zero, the resolution is
  // not in [1, kMaxSpiralTextureSide], or k lies outside [1/256, 1/4].
  SpiralTexture(const ParametricPlane& rectangle, int width_px, int height_px, double k);
  static SpiralTexture FromJson(const nlohmann::json& json);
  // Fig. 3-1: a 3D continuous rayset, reconstructed by texture mapping.
  static Taxonomy ClassTaxonomy();

  const ParametricPlane& rectangle() const { return rectangle_; }
  // M and N: the resolution in the perpendicular direction.
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  const SpiralDirections& directions() const { return directions_; }
  // The rectangle's frame: unit x, y (along its edges) and normal z, in world coordinates.
  const Mat3& world_from_local() const { return world_from_local_; }
  Vec3 ToLocalDirection(const Vec3& world) const { return world_from_local_.transpose() * world; }

  // ceil(R_x M) and ceil(R_y N) for direction sample q (at least 1).
  int ImageWidth(int q) const { return image_width_[q]; }
  int ImageHeight(int q) const { return image_height_[q]; }
  // Σ_q ImageWidth(q) · ImageHeight(q).
  std::int64_t SampleCount() const;
  // Whether lattice point u = (u, v, l) belongs to the texture's domain.
  bool Contains(const Params& u) const;

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  ParametricPlane rectangle_;
  int width_px_ = 0;
  int height_px_ = 0;
  SpiralDirections directions_;
  Mat3 world_from_local_ = Mat3::Identity();
  std::vector<int> image_width_;
  std::vector<int> image_height_;
  Lattice lattice_;
};

}  // namespace rayset::raysets
