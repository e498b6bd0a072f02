#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/camera.h"
#include "rayset/core/rayset.h"

namespace rayset::raysets {

// Where a line meets a camera field's support surface.
struct SurfaceCrossing {
  // Continuous grid coordinates (column, row) of the crossing point F(u, v).
  double u = 0;
  double v = 0;
  // The crossing point is origin + t · direction.
  double t = 0;
  // The viewing direction of the ideal camera at F(u, v) (unit): n(u, v) of Eq. 6-1.
  Vec3 normal = Vec3::UnitZ();
};

// The support surface of a camera field (Eq. 6-1), parameterised in grid units: reference
// camera (col, row) sits at F(col, row), looking along n(col, row). Implementations: the plane
// (Eq. 6-2) and the cylinder (Eq. 6-3).
class SupportSurface {
 public:
  virtual ~SupportSurface() = default;

  // "plane" or "cylinder".
  virtual std::string kind() const = 0;
  // F(u, v).
  virtual Vec3 Point(double u, double v) const = 0;
  // The world-from-camera rotation of the ideal camera at F(u, v) (OpenCV convention): columns
  // are the image x axis (the normalised ∂F/∂p of Eq. 6-1, up to sign), the image y axis (∂F/∂q)
  // and the viewing direction n(u, v).
  virtual Mat3 CameraRotation(double u, double v) const = 0;
  // Where the line origin + t · direction crosses the surface travelling the way the cameras
  // look (a ray entering an inward cylinder, leaving an outward one, crossing a plane along
  // its normal); t may be negative (the surface lies behind the origin). nullopt when the line
  // misses the surface or crosses it the other way.
  virtual std::optional<SurfaceCrossing> Intersect(const Vec3& origin,
                                                   const Vec3& direction) const = 0;
  // Crossings of many lines from one origin (one virtual call per image row).
  void IntersectMany(const Vec3& origin, const Vec3* directions, int count,
                     std::optional<SurfaceCrossing>* out) const;
  // The distance between horizontally adjacent grid points: the baseline b of the field's
  // stereo disparities d = f · b / z.
  virtual double ColumnBaseline() const = 0;
  // Whether the columns wrap around (a full cylinder): column `cols` is column 0.
  virtual bool periodic_columns() const { return false; }
  virtual nlohmann::json ToJson() const = 0;
  // A one-line description for reports.
  virtual std::string Describe() const = 0;
};

// Eq. 6-2: F(u, v) = origin + u · column_step + v · row_step, all cameras looking along the
// unit normal with image axes `right` and `down`.
class PlanarSurface final : public SupportSurface {
 public:
  // Throws InputError when the steps are dependent or the frame is not a rotation whose third
  // column is the plane's normal (within 1e-6).
  PlanarSurface(const Vec3& origin, const Vec3& column_step, const Vec3& row_step,
                const Mat3& camera_rotation);
  static PlanarSurface FromJson(const nlohmann::json& json);

  const Vec3& origin() const { return origin_; }
  const Vec3& column_step() const { return column_step_; }
  const Vec3& row_step() const { return row_step_; }

  std::string kind() const override { return "plane"; }
  Vec3 Point(double u, double v) const override;
  Mat3 CameraRotation(double, double) const override { return rotation_; }
  std::optional<SurfaceCrossing> Intersect(const Vec3& origin,
                                           const Vec3& direction) const override;
  double ColumnBaseline() const override { return column_step_.norm(); }
  nlohmann::json ToJson() const override;
  std::string Describe() const override;

 private:
  Vec3 origin_, column_step_, row_step_;
  Mat3 rotation_;
  // Rows of the pseudo-inverse of [column_step row_step]: (u, v) of an in-plane offset.
  Vec3 u_row_, v_row_;
};

// Eq. 6-3: cameras on a cylinder of radius R about the axis through `axis_point` along the
// unit `axis`. Column u sits at angle θ(u) = θ0 + u · Δθ (measured from `reference` towards
// axis × reference), row v at height h0 + v · Δh along the axis. Cameras face the axis
// (inward, k = 1) or away from it (outward, k = 0); their image y axis is ±axis (`down_sign`).
class CylindricalSurface final : public SupportSurface {
 public:
  struct Params {
    Vec3 axis_point = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();
    // A unit vector perpendicular to the axis: angle 0.
    Vec3 reference = Vec3::UnitX();
    double radius = 1;
    double theta0_rad = 0;
    double dtheta_rad = 0.1;
    double h0 = 0;
    double dh = 0.1;
    bool inward = true;
    // +1: the image y axis is +axis; −1: −axis.
    int down_sign = -1;
    // The number of columns, for the periodicity check; 0 for none.
    int columns = 0;
  };
  // Throws InputError for a non-positive radius, zero steps or axes that are not unit and
  // perpendicular. Columns wrap when columns · |Δθ| is 2π (within 1e-6).
  explicit CylindricalSurface(const Params& params);
  static CylindricalSurface FromJson(const nlohmann::json& json);

  const Params& params() const { return p_; }

  std::string kind() const override { return "cylinder"; }
  Vec3 Point(double u, double v) const override;
  Mat3 CameraRotation(double u, double v) const override;
  std::optional<SurfaceCrossing> Intersect(const Vec3& origin,
                                           const Vec3& direction) const override;
  double ColumnBaseline() const override;
  bool periodic_columns() const override { return periodic_; }
  nlohmann::json ToJson() const override;
  std::string Describe() const override;

 private:
  Vec3 Radial(double theta_rad) const;
  Params p_;
  Vec3 binormal_;  // axis × reference
  bool periodic_ = false;
};

// A camera field (Eqs. 6-1 to 6-3) as a 4D rayset: U = (u, v, s, t), (u, v) continuous grid
// coordinates on the support surface and (s, t) continuous pixel coordinates of the ideal
// camera there (focal lengths fx, fy, principal point cx, cy). The ray starts at F(u, v) and
// points along f · n(u, v) + s′ · ∂F̂/∂p + t′ · ∂F̂/∂q with (s′, t′) = ((s − cx) f/fx,
// (t − cy) f/fy).
//
// Reverse mapping: free space; (u, v) is where the ray's line crosses the surface, (s, t)
// where its direction meets the image plane of the camera there. nullopt when the line misses
// the surface or points away from the image plane.
class CameraFieldRayset final : public Rayset {
 public:
  static constexpr const char* kType = "camera_field";

  // `columns` × `rows` cameras with the given intrinsics (no lens distortion). Throws InputError
  // for an empty grid or invalid intrinsics.
  CameraFieldRayset(std::shared_ptr<const SupportSurface> surface, int columns, int rows,
                    const Intrinsics& intrinsics);
  static CameraFieldRayset FromJson(const nlohmann::json& json);
  // Fig. 3-1: 4D continuous; depth warping when disparities are attached.
  static Taxonomy ClassTaxonomy();

  const SupportSurface& surface() const { return *surface_; }
  std::shared_ptr<const SupportSurface> shared_surface() const { return surface_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  const Intrinsics& intrinsics() const { return intrinsics_; }
  // The ideal reference camera at grid point (u, v).
  PinholeCamera IdealCamera(double u, double v) const;

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  std::shared_ptr<const SupportSurface> surface_;
  int columns_ = 0, rows_ = 0;
  Intrinsics intrinsics_;
  Lattice lattice_;
};

// Reads a surface from its ToJson(), dispatching on "surface".
std::unique_ptr<SupportSurface> SupportSurfaceFromJson(const nlohmann::json& json);

}  // namespace rayset::raysets
