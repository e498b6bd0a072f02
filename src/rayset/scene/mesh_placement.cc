#include "rayset/scene/mesh_placement.h"

#include <cmath>
#include <numbers>

#include "rayset/core/error.h"

namespace rayset::scene {

void MeshPlacement::Check() const {
  CheckInput(up_axis == 'x' || up_axis == 'y' || up_axis == 'z',
             "mesh up axis '{}' must be x, y or z", up_axis);
  CheckInput(std::isfinite(height_m) && height_m > 0, "mesh height {} must be positive", height_m);
  CheckInput(base_center.allFinite() && std::isfinite(yaw_deg),
             "mesh position and yaw must be finite");
}

void PlaceMesh(const MeshPlacement& placement, TriangleMesh* mesh) {
  placement.Check();
  // A rotation taking the mesh's up axis to +z (right-handed: cyclic permutations of axes).
  Mat3 up_to_z = Mat3::Identity();
  if (placement.up_axis == 'y') up_to_z << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  if (placement.up_axis == 'x') up_to_z << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  const double yaw_rad = placement.yaw_deg * std::numbers::pi / 180;
  const Mat3 rotation = Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix() * up_to_z;
  mesh->Transform(rotation, 1.0, Vec3::Zero());
  const Bounds3 box = mesh->bounds();
  const double height = box.sizes().z();
  CheckInput(height > 0, "mesh is flat along its up axis '{}'", placement.up_axis);
  const double scale = placement.height_m / height;
  const Vec3 base(box.center().x(), box.center().y(), box.min().z());
  mesh->Transform(Mat3::Identity(), scale, placement.base_center - scale * base);
}

}  // namespace rayset::scene
