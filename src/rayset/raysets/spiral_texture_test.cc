#include "rayset/raysets/spiral_texture.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

// Gauss–Legendre quadrature of Eq. 4-6's integrand on `pieces` sub-intervals of 8 nodes: an
// independent evaluation of E(φ, m).
double EllipticEByQuadrature(double phi, double m, int pieces = 400) {
  static const double kNode[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                  0.9602898564975363};
  static const double kWeight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                    0.1012285362903763};
  double sum = 0;
  const double h = phi / pieces;
  for (int p = 0; p < pieces; ++p) {
    const double mid = (p + 0.5) * h;
    for (int i = 0; i < 4; ++i) {
      for (double sign : {-1.0, 1.0}) {
        const double s = std::sin(mid + sign * kNode[i] * h / 2);
        sum += kWeight[i] * h / 2 * std::sqrt(1 - m * s * s);
      }
    }
  }
  return sum;
}

Vec3 RandomHemisphereDirection(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Vec3 d(normal(rng), normal(rng), normal(rng));
  d.z() = std::abs(d.z());
  return d.normalized();
}

double AngleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(EllipticE, MatchesKnownValues) {
  // Closed forms: E(φ, 0) = φ, E(φ, 1) = sin φ.
  EXPECT_NEAR(EllipticE(0.7, 0), 0.7, 1e-15);
  EXPECT_NEAR(EllipticE(1.1, 1), std::sin(1.1), 1e-14);
  // Complete integrals: E(1/2) and E(−1) = √2 E(1/2) (imaginary-modulus transformation); values
  // of the DLMF / mpmath.ellipe to 16 digits.
  EXPECT_NEAR(EllipticE(kPi / 2, 0.5), 1.3506438810476755, 1e-14);
  EXPECT_NEAR(EllipticE(kPi / 2, -1), 1.9100988945138560, 1e-14);
  EXPECT_NEAR(EllipticE(kPi / 2, -1), std::sqrt(2.0) * EllipticE(kPi / 2, 0.5), 1e-14);
  // Incomplete integrals (mpmath.ellipe), including the spiral's large negative parameters.
  EXPECT_NEAR(EllipticE(0.7, 0.3), 0.68414060780670029, 1e-14);
  EXPECT_NEAR(EllipticE(1.2, -4), 1.8210889939492271, 1e-13);
  EXPECT_NEAR(EllipticE(0.4, -100), 0.91932355201266209, 1e-13);
  EXPECT_NEAR(EllipticE(kPi / 2, -256), 16.145538151395223, 1e-12);
  EXPECT_NEAR(EllipticE(kPi / 2, -1024), 32.083617651561211, 1e-12);
  // Odd in φ and periodic beyond π/2.
  EXPECT_NEAR(EllipticE(-0.9, 0.2), -0.87892580980968702, 1e-14);
  EXPECT_NEAR(EllipticE(2.5, 0.6), 1.9804571634488058, 1e-14);
}

TEST(EllipticE, AgreesWithQuadrature) {
  for (double m : {-576.0, -50.0, -1.0, 0.0, 0.4, 0.9}) {
    for (double phi : {0.1, 0.5, 1.0, 1.5, kPi / 2}) {
      EXPECT_NEAR(EllipticE(phi, m), EllipticEByQuadrature(phi, m), 1e-11 * (1 + std::abs(m)))
          << "phi " << phi << " m " << m;
    }
  }
}

TEST(EllipticE, RejectsComplexValues) {
  EXPECT_THROW(EllipticE(1.2, 2), InputError);
  EXPECT_THROW(EllipticE(2.0, 1.5), InputError);
  EXPECT_THROW(EllipticE(std::nan(""), 0), InputError);
}

TEST(SpiralSampleCount, MatchesThesis) {
  // Section 4.2.1 and 4.2.6: 42 and 93 directions at k = 1/16 and 1/24; 164 at 1/32.
  EXPECT_EQ(SpiralSampleCount(1.0 / 16), 42);
  EXPECT_EQ(SpiralSampleCount(1.0 / 24), 93);
  EXPECT_EQ(SpiralSampleCount(1.0 / 32), 164);
}

TEST(SpiralSampleCount, RejectsKOutsideRange) {
  EXPECT_THROW(SpiralSampleCount(0), InputError);
  EXPECT_THROW(SpiralSampleCount(-0.1), InputError);
  EXPECT_THROW(SpiralSampleCount(0.26), InputError);
  EXPECT_THROW(SpiralDirections(1.0), InputError);
  EXPECT_EQ(SpiralSampleCount(0.25), SpiralDirections(0.25).count());
}

TEST(SpiralDirections, LengthIsTheArcLengthOfEq44) {
  const double k = 1.0 / 24;
  const SpiralDirections spiral(k);
  // Polyline length of the curve of Eq. 4-4.
  const double alpha_end = spiral.max_alpha_rad();
  const int steps = 200000;
  double polyline = 0;
  Vec3 previous = SpiralDirections::Point(k, 0);
  for (int i = 1; i <= steps; ++i) {
    const Vec3 p = SpiralDirections::Point(k, alpha_end * i / steps);
    polyline += (p - previous).norm();
    previous = p;
  }
  EXPECT_NEAR(spiral.Length(alpha_end), polyline, 1e-6);
  // The curve runs from the pole to the equator.
  EXPECT_NEAR(SpiralDirections::Point(k, 0).z(), 1, 1e-15);
  EXPECT_NEAR(SpiralDirections::Point(k, alpha_end).z(), 0, 1e-15);
}

TEST(SpiralDirections, TabulatedParametersAreEquallySpacedAlongTheSpiral) {
  for (double k : {1.0 / 16, 1.0 / 24, 1.0 / 32}) {
    const SpiralDirections spiral(k);
    for (int q = 0; q < spiral.count(); ++q) {
      // Eq. 4-8.
      EXPECT_NEAR(spiral.Length(spiral.alpha_rad(q)), q * 2 * k * kPi, 1e-11);
      EXPECT_NEAR(spiral.direction(q).norm(), 1, 1e-15);
      EXPECT_GE(spiral.direction(q).z(), 0);
      if (q > 0) {
        EXPECT_GT(spiral.alpha_rad(q), spiral.alpha_rad(q - 1));
      }
    }
  }
}

// Share of the samples in each of 8 cells of equal solid angle (4 bands of equal z-range × 2
// yaw sectors), divided by the cell's share of the hemisphere: the worst |ratio − 1|.
double WorstDensityDeviation(double k) {
  const SpiralDirections spiral(k);
  std::vector<int> cells(8, 0);
  for (int q = 0; q < spiral.count(); ++q) {
    const Vec3& d = spiral.direction(q);
    double yaw = std::atan2(d.y(), d.x());
    if (yaw < 0) yaw += 2 * kPi;
    const int band = std::min(3, int((1 - d.z()) * 4));
    const int sector = std::min(1, int(yaw / kPi));
    ++cells[band * 2 + sector];
  }
  double worst = 0;
  for (int count : cells) worst = std::max(worst, std::abs(count * 8.0 / spiral.count() - 1));
  return worst;
}

TEST(SpiralDirections, SamplesPerUnitSolidAngleBecomeEvenAsKShrinks) {
  // Each sample covers a (2kπ)² patch, so n(k) (2kπ)² → 2π, the hemisphere's solid angle.
  double previous_total_error = 1;
  for (double k : {1.0 / 16, 1.0 / 32, 1.0 / 64, 1.0 / 128, 1.0 / 256}) {
    const double coverage = SpiralSampleCount(k) * std::pow(2 * k * kPi, 2) / (2 * kPi);
    const double error = std::abs(coverage - 1);
    EXPECT_LT(error, previous_total_error) << "k " << k;
    previous_total_error = error;
  }
  EXPECT_LT(previous_total_error, 0.01);
  // Locally: every equal-area cell holds its share of the samples, ever more exactly.
  const double coarse = WorstDensityDeviation(1.0 / 32);
  const double fine = WorstDensityDeviation(1.0 / 128);
  const double finest = WorstDensityDeviation(1.0 / 512);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(finest, fine);
  EXPECT_LT(finest, 0.025);
}

TEST(SpiralDirections, Nearest4ContainsTheNearestSample) {
  std::mt19937 rng(7);
  for (double k : {1.0 / 16, 1.0 / 24, 1.0 / 32}) {
    const SpiralDirections spiral(k);
    for (int trial = 0; trial < 4000; ++trial) {
      const Vec3 d = RandomHemisphereDirection(rng);
      int brute = 0;
      for (int q = 1; q < spiral.count(); ++q) {
        if (spiral.direction(q).dot(d) > spiral.direction(brute).dot(d)) brute = q;
      }
      const SpiralDirections::Neighbours n4 = spiral.Nearest4(d);
      float weight_sum = 0;
      for (float w : n4.weight) {
        EXPECT_GE(w, 0);
        weight_sum += w;
      }
      EXPECT_NEAR(weight_sum, 1, 1e-6);
      const int nearest = spiral.Nearest(d);
      EXPECT_NEAR(AngleBetween(spiral.direction(nearest), d),
                  AngleBetween(spiral.direction(brute), d), 1e-12)
          << "k " << k << " direction " << d.transpose() << " brute " << brute << " lookup "
          << nearest;
      // Above the last turn, no direction is further from its nearest sample than the pitch.
      if (std::acos(d.z()) < kPi / 2 - 2 * k * kPi) {
        EXPECT_LT(AngleBetween(spiral.direction(brute), d), 2 * k * kPi);
      }
    }
  }
}

TEST(SpiralDirections, Nearest4ReproducesSamples) {
  const SpiralDirections spiral(1.0 / 24);
  for (int q = 0; q < spiral.count(); ++q) {
    const SpiralDirections::Neighbours n4 = spiral.Nearest4(spiral.direction(q));
    float weight_of_q = 0;
    for (int i = 0; i < 4; ++i) weight_of_q += n4.sample[i] == q ? n4.weight[i] : 0;
    EXPECT_NEAR(weight_of_q, 1, 1e-5) << "sample " << q;
  }
}

TEST(AdaptiveScale, ProductIsTheProjectedArea) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 d = RandomHemisphereDirection(rng);
    const AdaptiveScale r = AdaptiveScaleFor(d);
    // First property under Eq. 4-9: R_x R_y = z.
    EXPECT_NEAR(r.x * r.y, d.z(), 1e-12);
    // Second: R_x = 1 ⇔ x = 0 (and R_x < 1 otherwise), likewise for y.
    EXPECT_LE(r.x, 1 + 1e-12);
    EXPECT_LE(r.y, 1 + 1e-12);
    if (std::abs(d.x()) > 1e-3) {
      EXPECT_LT(r.x, 1 - 1e-9);
    }
    if (std::abs(d.y()) > 1e-3) {
      EXPECT_LT(r.y, 1 - 1e-9);
    }
  }
}

TEST(AdaptiveScale, IsOneAcrossThePerpendicularAxis) {
  for (double angle : {0.0, 0.3, 0.9, 1.4}) {
    const Vec3 in_yz(0, std::sin(angle), std::cos(angle));
    EXPECT_NEAR(AdaptiveScaleFor(in_yz).x, 1, 1e-15);
    EXPECT_NEAR(AdaptiveScaleFor(in_yz).y, std::cos(angle), 1e-15);
    const Vec3 in_xz(std::sin(angle), 0, std::cos(angle));
    EXPECT_NEAR(AdaptiveScaleFor(in_xz).y, 1, 1e-15);
    EXPECT_NEAR(AdaptiveScaleFor(in_xz).x, std::cos(angle), 1e-15);
  }
}

TEST(SampleRatio, ClosedFormMatchesThesisRange) {
  // Section 4.2.3: h ∈ [3.09, 3.13] for k ∈ [1/32, 1/16] and h → π as k → 0.
  for (double inverse_k = 16; inverse_k <= 32; inverse_k += 1) {
    const double h = SampleRatioClosedForm(1 / inverse_k);
    EXPECT_GE(h, 3.09);
    EXPECT_LE(h, 3.13);
  }
  EXPECT_NEAR(SampleRatioClosedForm(1.0 / 16), 3.0937, 1e-4);
  EXPECT_NEAR(SampleRatioClosedForm(1e-4), kPi, 1e-6);
  EXPECT_LT(SampleRatioClosedForm(1.0 / 64), SampleRatioClosedForm(1.0 / 128));
}

TEST(SampleRatio, ClosedFormMatchesIntegralOfEq411) {
  // Eq. 4-11's integral, ∫ MN z(θ) |P'(θ)| dθ / (2kπ), by the midpoint rule.
  for (double k : {1.0 / 16, 1.0 / 24, 1.0 / 32}) {
    const int steps = 200000;
    const double end = kPi / (2 * k);
    double integral = 0;
    for (int i = 0; i < steps; ++i) {
      const double alpha = (i + 0.5) * end / steps;
      integral += std::cos(k * alpha) * std::sqrt(k * k + std::pow(std::sin(k * alpha), 2));
    }
    integral *= end / steps / (2 * k * kPi);
    EXPECT_NEAR(SpiralTextureSampleCountClosedForm(k, 1, 1), integral, 1e-8 * integral);
    EXPECT_NEAR(TwoPlaneSampleCount(k, 1, 1) / integral, SampleRatioClosedForm(k), 1e-7);
  }
}

TEST(SampleRatio, CountedSamplesApproachTheClosedForm) {
  // Counting the pixels of the adaptive images of a 1024 × 1024 texture: h = m' / Σ_q w_q h_q.
  // The count is a Riemann sum of Eq. 4-11's integral whose first term, the pole sample, has
  // full weight: it exceeds the integral by about half a sample, 2.5 % at k = 1/16.
  const ParametricPlane rectangle{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  double previous_gap = 1;
  for (double k : {1.0 / 16, 1.0 / 24, 1.0 / 32, 1.0 / 64}) {
    const SpiralTexture texture(rectangle, 1024, 1024, k);
    const double counted = TwoPlaneSampleCount(k, 1024, 1024) / double(texture.SampleCount());
    const double gap = std::abs(counted / SampleRatioClosedForm(k) - 1);
    EXPECT_LT(gap, 0.03) << "k " << k;
    EXPECT_LT(gap, previous_gap) << "k " << k;
    previous_gap = gap;
  }
  // As k → 0 the count approaches π.
  const SpiralTexture fine(rectangle, 256, 256, 1.0 / 128);
  EXPECT_NEAR(TwoPlaneSampleCount(1.0 / 128, 256, 256) / double(fine.SampleCount()), kPi, 0.03);
}

TEST(SpiralTexture, SupportFollowsEq410) {
  const ParametricPlane rectangle{Vec3(1, 2, 3), Vec3(0, 0.5, 0), Vec3(0, 0, 0.25)};
  const SpiralTexture texture(rectangle, 64, 32, 1.0 / 16);
  const SpiralDirections& spiral = texture.directions();
  for (int q = 0; q < spiral.count(); q += 5) {
    const AdaptiveScale scale = AdaptiveScaleFor(spiral.direction(q));
    EXPECT_EQ(texture.ImageWidth(q), int(std::ceil(scale.x * 64 - 1e-9)));
    Params u(3);
    u << 10.5, 7.5, q;
    const Ray ray = texture.Support(u);
    // The ray leaves the rectangle at (u / R_x, v / R_y) perpendicular pixels...
    const Vec3 expected_origin = rectangle.At(10.5 / scale.x / 64, 7.5 / scale.y / 32);
    EXPECT_NEAR((ray.origin - expected_origin).norm(), 0, 1e-12);
    // ...along sample q's direction; the rectangle's normal is world +x here.
    const Vec3 local = texture.ToLocalDirection(ray.direction);
    EXPECT_NEAR((local - spiral.direction(q)).norm(), 0, 1e-9);
    EXPECT_NEAR(texture.world_from_local().col(2).dot(Vec3::UnitX()), 1, 1e-15);
    // Reverse maps it back.
    const std::optional<Params> back = texture.Reverse(ray);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back - u).norm(), 0, 1e-7);
  }
  // A direction off the spiral, or from behind, has no parameters.
  EXPECT_FALSE(texture.Reverse(Ray(Vec3(1, 2.1, 3.1), Vec3(1, 0.01, 0.3))).has_value());
  EXPECT_FALSE(texture.Reverse(Ray(Vec3(1, 2.1, 3.1), Vec3(-1, 0, 0))).has_value());
}

TEST(SpiralTexture, DomainIsTheAdaptiveImages) {
  const ParametricPlane rectangle{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  const SpiralTexture texture(rectangle, 40, 30, 1.0 / 16);
  std::int64_t inside = 0;
  texture.ForEachSample(
      [&](std::int64_t, const Params& u, const Ray&) { inside += texture.Contains(u) ? 1 : 0; });
  EXPECT_EQ(inside, texture.SampleCount());
  EXPECT_EQ(texture.ImageWidth(0), 40);
  EXPECT_EQ(texture.ImageHeight(0), 30);
}

TEST(SpiralTexture, JsonRoundTripAndBadInput) {
  const ParametricPlane rectangle{Vec3::Zero(), Vec3(2, 0, 0), Vec3(0, 1, 0)};
  const SpiralTexture texture(rectangle, 20, 10, 1.0 / 24);
  const SpiralTexture copy = SpiralTexture::FromJson(texture.ToJson());
  EXPECT_EQ(copy.directions().count(), 93);
  EXPECT_EQ(copy.SampleCount(), texture.SampleCount());
  EXPECT_THROW(SpiralTexture(rectangle, 20, 10, 0.3), InputError);
  EXPECT_THROW(SpiralTexture(rectangle, 0, 10, 0.1), InputError);
  EXPECT_THROW(
      SpiralTexture(ParametricPlane{Vec3::Zero(), Vec3(1, 0, 0), Vec3(1, 1, 0)}, 4, 4, 0.1),
      InputError);
}

}  // namespace
}  // namespace rayset::raysets
