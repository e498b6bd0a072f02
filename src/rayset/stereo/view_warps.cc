#include "rayset/stereo/view_warps.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "rayset/core/error.h"

namespace rayset::stereo {

ViewWarps::ViewWarps(std::vector<PixelIndex> positions, int width, int height)
    : positions_(std::move(positions)), width_(width), height_(height) {
  CheckInput(!positions_.empty(), "a set of views needs at least one view");
  CheckInput(width > 0 && height > 0, "view size {}x{} must be positive", width, height);
  std::set<PixelIndex> seen;
  for (std::size_t s = 0; s < positions_.size(); ++s)
    CheckInput(seen.insert(positions_[s]).second, "views share the lattice position ({}, {})",
               positions_[s][0], positions_[s][1]);
}

PlanarFieldLattice PlanarFieldLatticeFromCameras(const std::vector<PinholeCamera>& cameras) {
  CheckInput(!cameras.empty(), "a camera field needs at least one camera");
  const PinholeCamera& ref = cameras.front();
  const Intrinsics& k = ref.intrinsics();
  CheckInput(!k.has_distortion(), "camera 0 has lens distortion; undistort the images first");
  CheckInput(std::abs(k.fx - k.fy) <= 1e-6 * k.fx,
             "camera 0 has fx = {} != fy = {}; the lattice needs square pixels", k.fx, k.fy);
  const Mat3 cam_from_world = ref.cam_from_world().linear();
  // Centres in camera 0's frame (x right, y down), relative to camera 0.
  std::vector<Vec3> offsets;
  double extent = 0;
  for (const PinholeCamera& camera : cameras)
    extent = std::max(extent, (camera.center() - ref.center()).norm());
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const Intrinsics& ki = cameras[i].intrinsics();
    CheckInput(ki.width == k.width && ki.height == k.height && ki.fx == k.fx && ki.fy == k.fy &&
                   ki.cx == k.cx && ki.cy == k.cy && !ki.has_distortion(),
               "camera {} has other intrinsics than camera 0; a planar field needs identical "
               "cameras",
               i);
    const Mat3 relative = cam_from_world * cameras[i].world_from_cam().linear();
    CheckInput((relative - Mat3::Identity()).norm() <= 1e-6,
               "camera {} is rotated against camera 0; a planar field needs parallel cameras", i);
    const Vec3 t = cam_from_world * (cameras[i].center() - ref.center());
    CheckInput(std::abs(t.z()) <= 1e-6 * std::max(extent, 1.0),
               "camera {} lies {} in front of camera 0's image plane; a planar field needs its "
               "centres in one plane parallel to the images",
               i, t.z());
    offsets.push_back(t);
  }
  double baseline = INFINITY;
  for (int axis : {0, 1}) {
    for (const Vec3& t : offsets)
      if (std::abs(t[axis]) > 1e-9 * std::max(extent, 1.0))
        baseline = std::min(baseline, std::abs(t[axis]));
    if (std::isfinite(baseline)) break;
  }
  if (!std::isfinite(baseline)) baseline = 1;  // a single camera
  std::vector<PixelIndex> positions;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const double u = offsets[i].x() / baseline, v = offsets[i].y() / baseline;
    const PixelIndex p = {int(std::lround(u)), int(std::lround(v))};
    CheckInput(std::abs(u - p[0]) <= 0.01 && std::abs(v - p[1]) <= 0.01,
               "camera {} sits at ({:.3f}, {:.3f}) baselines from camera 0, off the square grid "
               "of the field",
               i, u, v);
    positions.push_back(p);
  }
  return {ViewWarps(std::move(positions), k.width, k.height), baseline};
}

void CheckLatticeCells(const ViewWarps& warps, const std::vector<std::array<int, 2>>& cells) {
  CheckInput(int(cells.size()) == warps.num_views(), "{} grid cells for {} views", cells.size(),
             warps.num_views());
  for (int s = 0; s < warps.num_views(); ++s) {
    const PixelIndex& o = warps.position(s);
    const std::array<int, 2> shift = {cells[0][0] - warps.position(0)[0],
                                      cells[0][1] - warps.position(0)[1]};
    CheckInput(cells[s][0] - o[0] == shift[0] && cells[s][1] - o[1] == shift[1],
               "view {} has grid cell [{}, {}] but its camera centre sits at column {}, row {} of "
               "the field's lattice",
               s, cells[s][0], cells[s][1], o[0] + shift[0], o[1] + shift[1]);
  }
}

}  // namespace rayset::stereo
