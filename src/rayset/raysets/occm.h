#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/attributes.h"
#include "rayset/core/image.h"
#include "rayset/core/rayset.h"
#include "rayset/raysets/occm_cylinder.h"

namespace rayset::raysets {

// Object centred concentric mosaics (Section 4.1): the rayset of a bounding cylinder
// (occm_cylinder.h) and its samples.

// How the support function is sampled (Section 4.1.2): uniformly in r over [−R, R] (not the
// √-spacing of the original concentric mosaics) and in α over [0, 2π), and uniformly in v.
struct OccmSamplingOptions {
  // N, the number of mosaics (samples of r); 0: derived from `rows` and the cylinder's
  // diameter-to-height ratio, or from `resolution`.
  int mosaics = 0;
  // V, the vertical resolution of a mosaic; 0: derived like `mosaics`.
  int rows = 0;
  // M, the number of angles (the horizontal resolution of a mosaic); 0: the nearest even number
  // to π·N, which makes the spacing along the rim, 2πR / M, equal to the radial spacing 2R / N
  // (the thesis's 175 mosaics and 540 angles are within 3% of this).
  int angles = 0;
  // When neither `mosaics` nor `rows` is given: the larger of N and V (the thesis's Happy Buddha
  // has 336 rows); the other keeps N / V = 2R / height (Section 4.1.2).
  int resolution = 336;

  // Throws InputError for negative counts or a resolution below 2.
  void Check() const;
};

// N, M and V of a lattice.
struct OccmSize {
  int mosaics = 0;
  int angles = 0;
  int rows = 0;
  std::int64_t samples() const { return std::int64_t(mosaics) * angles * rows; }
};

// The counts for `cylinder` under `options`: unset counts are derived so that N / V equals the
// diameter-to-height ratio 2R / height.
OccmSize DeriveOccmSize(const OccmCylinder& cylinder, const OccmSamplingOptions& options);

// The support function of Eq. 4-1 over the lattice (r, α, v):
//   S_x = O_x + R cos(α + arccos(r / R)),  S_y = O_y + R sin(α + arccos(r / R)),  S_z = O_z + v,
//   S_θ = α − π/2,  S_φ ≡ 0   (in the cylinder's frame; Support returns world rays).
// Lattice axes, in this order (the first varies fastest): r (N samples at cell centres of
// [−R, R]), α (M samples from 0, periodic), v (V samples at cell centres from the top down).
class OccmRayset final : public Rayset {
 public:
  // Throws InputError for an invalid cylinder or counts below 1.
  OccmRayset(const OccmCylinder& cylinder, const OccmSize& size);
  // Rebuilds the rayset from ToJson's output; throws InputError naming the missing or bad key.
  static OccmRayset FromJson(const nlohmann::json& json);

  static constexpr const char* kType = "occm";

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  // Eq. 4-3 for a horizontal ray (in the cylinder's frame): α = atan2(d_y, d_x) + π/2 and
  // r = ±√(|O' − P'|² − ((O' − P') · d')² / |d'|²), signed as Eq. 4-3 chooses it (r ≥ 0 when
  // d_x (O_y − P_y) ≤ d_y (O_x − P_x)), v = P_z − O_z. Eq. 4-3 as printed also turns α by π
  // for r < 0; that would reverse the ray of Eq. 4-1, so α = atan2(d_y, d_x) + π/2 for both
  // signs (Support(Reverse(ray)) lies on the ray's line, pointing its way: the tests check it).
  // nullopt for a ray that is not horizontal, misses the cylinder, or passes above or below it.
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override;
  nlohmann::json ToJson() const override;

  const OccmCylinder& cylinder() const { return cylinder_; }
  const OccmSize& size() const { return size_; }
  double radius_step_m() const { return 2 * cylinder_.radius_m / size_.mosaics; }
  double angle_step_rad() const;
  double row_step_m() const { return cylinder_.height_m / size_.rows; }
  // r_i, α_j and v_k of lattice sample indices.
  double Radius(int i) const { return lattice_.axis(0).Value(i); }
  double Angle(int j) const { return lattice_.axis(1).Value(j); }
  double Height(int k) const { return lattice_.axis(2).Value(k); }
  // The distance a ray of radius r travels inside the cylinder, 2√(R² − r²) (Eq. 4-2).
  double ChordLength(double r) const;

  // The rays with angles j ∈ [first_angle, first_angle + count), as a rayset of their own (to
  // sample the mosaics a slab at a time). Throws InputError for a range outside [0, M).
  OccmRayset AngleSlab(int first_angle, int count) const;
  int first_angle() const { return first_angle_; }

 private:
  OccmRayset(const OccmCylinder& cylinder, const OccmSize& size, int first_angle, int count);

  OccmCylinder cylinder_;
  OccmSize size_;
  int first_angle_ = 0;
  Lattice lattice_;
};

// Eq. 4-2, generalised to `bits` (8 as in the thesis, or 16): with L = 2^bits − 1,
//   d = 0 when the ray hits nothing, else L − round((L − 1) · depth / chord),
// chord = 2√(R² − r²) the ray's length inside the cylinder, so that depth 0 is L and the far
// side of the cylinder is 1. DequantizeDepth inverts it (up to the quantisation step).
std::uint16_t QuantizeDepth(double depth_m, double chord_m, int bits);
double DequantizeDepth(std::uint16_t code, double chord_m, int bits);

// A sampled OCCM: the rayset and, per sample, an sRGB colour, a depth code of Eq. 4-2 and a
// coverage. Columns (fixed r and α, all v from the top down) are contiguous, column (i, j) at
// index j · N + i, because rendering reads one column per output column (Section 4.1.3).
//
// The coverage is the fraction of the sample's cell (one radial by one vertical spacing around
// (r_i, v_k)) whose lines meet the object, in 1/255: a point-sampled silhouette is off by up to
// half a cell, and at about one cell a pixel that scatter alone keeps a long outline's IoU
// under 0.98; with the fraction the renderer places the silhouette inside the cell. It is 0
// exactly where the depth code is 0; set_depth_code sets it to 255 (a point sample) for a hit,
// set_coverage refines it.
class Occm {
 public:
  // All samples "no intersection", black, coverage 0. `depth_bits` is 8 or 16 (else
  // InputError).
  Occm(OccmRayset rayset, int depth_bits);

  const OccmRayset& rayset() const { return rayset_; }
  const OccmSize& size() const { return rayset_.size(); }
  int depth_bits() const { return depth_bits_; }

  // V RGB triples of column (i, j), top to bottom.
  std::uint8_t* color_column(int i, int j) { return color_.data() + ColumnOffset(i, j) * 3; }
  const std::uint8_t* color_column(int i, int j) const {
    return color_.data() + ColumnOffset(i, j) * 3;
  }
  // V depth codes of column (i, j); 8 bits: depth8_column, 16 bits: depth16_column.
  std::uint8_t* depth8_column(int i, int j) { return depth8_.data() + ColumnOffset(i, j); }
  const std::uint8_t* depth8_column(int i, int j) const {
    return depth8_.data() + ColumnOffset(i, j);
  }
  std::uint16_t* depth16_column(int i, int j) { return depth16_.data() + ColumnOffset(i, j); }
  const std::uint16_t* depth16_column(int i, int j) const {
    return depth16_.data() + ColumnOffset(i, j);
  }
  std::uint16_t depth_code(int i, int j, int k) const {
    return depth_bits_ == 8 ? depth8_column(i, j)[k] : depth16_column(i, j)[k];
  }
  // Also sets the coverage: 0 for code 0, else 255.
  void set_depth_code(int i, int j, int k, std::uint16_t code);
  // V coverages of column (i, j), top to bottom (255: the whole cell).
  const std::uint8_t* coverage_column(int i, int j) const {
    return coverage_.data() + ColumnOffset(i, j);
  }
  std::uint8_t coverage(int i, int j, int k) const { return coverage_column(i, j)[k]; }
  // Throws InputError for a coverage of 0 on a hit or above 0 on a miss (set the depth first).
  void set_coverage(int i, int j, int k, std::uint8_t coverage);
  // Stores one sample: the sRGB code of the linear colour and the depth code of Eq. 4-2 of
  // `depth_m` (along the ray from its start on the cylinder), black and code 0 where it is not
  // finite (nothing hit); the coverage as set_depth_code sets it.
  void set_sample(int i, int j, int k, const float linear_rgb[3], double depth_m);

  // Stores what a renderer sampled for `slab` (an AngleSlab of this rayset, or the rayset
  // itself): channel::kColor (linear RGB, encoded to sRGB here) and channel::kDepth (distance
  // along the ray from its start on the cylinder; +inf: none), indexed by the slab's lattice.
  // Samples with no intersection are stored black. Throws InputError when the channels are missing
  // or have the wrong size.
  void StoreSamples(const OccmRayset& slab, const AttributeStore& samples);

  // The mosaic of radius index i as images: colour (M × V, sRGB) and depth codes (M × V,
  // 16 bits), for Fig. 4-2-style pictures.
  ImageU8 MosaicColor(int i) const;
  ImageU16 MosaicDepth(int i) const;

  // Raw storage for the file format.
  std::vector<std::uint8_t>& color_bytes() { return color_; }
  const std::vector<std::uint8_t>& color_bytes() const { return color_; }
  std::vector<std::uint8_t>& depth8_bytes() { return depth8_; }
  const std::vector<std::uint8_t>& depth8_bytes() const { return depth8_; }
  std::vector<std::uint16_t>& depth16_values() { return depth16_; }
  const std::vector<std::uint16_t>& depth16_values() const { return depth16_; }
  std::vector<std::uint8_t>& coverage_bytes() { return coverage_; }
  const std::vector<std::uint8_t>& coverage_bytes() const { return coverage_; }

 private:
  std::int64_t ColumnOffset(int i, int j) const {
    return (std::int64_t(j) * rayset_.size().mosaics + i) * rayset_.size().rows;
  }

  OccmRayset rayset_;
  int depth_bits_ = 8;
  std::vector<std::uint8_t> color_;
  std::vector<std::uint8_t> depth8_;
  std::vector<std::uint16_t> depth16_;
  std::vector<std::uint8_t> coverage_;
};

}  // namespace rayset::raysets
