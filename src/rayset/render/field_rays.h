#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/render/camera_field_views.h"

namespace rayset::render {

// The geometry that every camera-field renderer needs for one output ray (6.2.2, 6.3.1).
//
// The ray's line crosses the support surface at C (grid coordinates (u, v)). Points on it are
// X(λ) = C + d̂ / λ: λ is the inverse distance from C along the unit direction d̂, 1/CM of
// Eq. 6-7. In the field's own units a point's disparity is D = κ · λ with κ = f · b / (d̂ · n):
// the stereo disparity, in pixels, that a camera at C looking along the normal n would give
// it, so that D ranges over the same values as the disparity maps.
struct FieldRayReference {
  const FieldView* view = nullptr;
  // Eq. 6-4: the bilinear weight of this grid point for the crossing C.
  float weight = 0;
  // The projection of X(λ) into the view: ((ax λ + bx) / (az λ + bz), (ay λ + by) / (az λ + bz))
  // in pixels. λ = 0 gives the vanishing point b_u of Fig. 6-1.
  double ax = 0, ay = 0, az = 0, bx = 0, by = 0, bz = 0;
  // σ = disparity_scale · s converts the view's inverse depth s = 1/z of X(λ), which is
  // λ / (az λ + bz), into the view's disparity units (f_x · b).
  double disparity_scale = 0;

  double Depth(double lambda) const { return az * lambda + bz; }
  // The view's inverse depth of X(λ); valid where Depth(λ) > 0.
  double InverseDepth(double lambda) const { return lambda / (az * lambda + bz); }
  // λ of the point whose disparity in this view is σ = disparity_scale · s (one division).
  double LambdaFromDisparity(double sigma) const {
    return sigma * bz / (disparity_scale - sigma * az);
  }
};

struct FieldRay {
  // False when the line misses the surface or crosses it outside the field's cell range; the
  // other members hold values only when it is true.
  bool in_field = false;
  // D = kappa · λ.
  double kappa = 0;
  // Points in front of the virtual camera have λ below this (+inf when the camera is on or
  // behind the surface).
  double lambda_max = std::numeric_limits<double>::infinity();
  // Crossing point C, unit direction d̂, and grid coordinates.
  Vec3 crossing = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
  double u = 0, v = 0;
  // The four grid points of the cell the ray crosses (fewer along a one-row or one-column
  // field), with the weights of Eq. 6-4.
  int count = 0;
  FieldRayReference refs[4];
};

// Builds the FieldRay of every pixel of a virtual camera, one image row at a time.
class FieldRayBuilder {
 public:
  FieldRayBuilder(const CameraField& field, const PinholeCamera& camera);
  // Fills `rays` (width() entries, which may hold the rays of another row) for image row y;
  // thread-safe.
  void Row(int y, FieldRay* rays) const;
  // Row y built into a buffer of the calling thread, valid until that thread's next call: a
  // row of rays is ~0.25 MB, too much to allocate and zero per row.
  const FieldRay* Row(int y) const;
  // The reference entry of grid point (column, row) for a ray with crossing C and unit
  // direction d̂.
  FieldRayReference Reference(int column, int row, const Vec3& crossing, const Vec3& direction,
                              float weight) const {
    FieldRayReference ref;
    projections_[std::size_t(row * field_.columns() + column)].Fill(crossing, direction, weight,
                                                                    &ref);
    return ref;
  }
  int width() const { return camera_.width(); }
  int height() const { return camera_.height(); }

 private:
  // One view's projection, set up once per virtual camera: four references per pixel are
  // built from it.
  struct ViewProjection {
    const FieldView* view = nullptr;
    // K R: world directions to the view's homogeneous pixel coordinates.
    Mat3 pixel_from_world;
    Vec3 center = Vec3::Zero();
    double disparity_scale = 0;
    // X(λ) = C + d̂/λ, so λ · X_cam = λ (R (C − C_u)) + R d̂ = λ A + B: the projection is linear
    // in homogeneous coordinates.
    void Fill(const Vec3& crossing, const Vec3& direction, float weight,
              FieldRayReference* ref) const {
      const Vec3 a = pixel_from_world * (crossing - center);
      const Vec3 b = pixel_from_world * direction;
      ref->view = view;
      ref->weight = weight;
      ref->ax = a.x();
      ref->ay = a.y();
      ref->az = a.z();
      ref->bx = b.x();
      ref->by = b.y();
      ref->bz = b.z();
      ref->disparity_scale = disparity_scale;
    }
  };

  const CameraField& field_;
  PinholeCamera camera_;
  std::vector<ViewProjection> projections_;
};

// The search range, in the pixels of the disparity maps.
struct DisparityRange {
  double min_px = 0;
  double max_px = 0;
};

}  // namespace rayset::render
