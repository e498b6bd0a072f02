#include "rayset/raysets/occm_depth_parallel.h"

#include <cmath>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::raysets {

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
      for (int k = 0; k < size.rows; ++k) {
        double depth = double(image.depth.at(c, k)) - plane_to_cylinder;
        if (depth < -tolerance) outside = true;
        if (depth > chord + tolerance) depth = INFINITY;
        occm.set_sample(i, int(j), k, image.color.pixel(c, k), depth);
      }
    }
  });
  CheckInput(!outside,
             "a depth parallel image sees something between its image plane and the bounding "
             "cylinder: the object does not fit in the cylinder");
  return occm;
}

}  // namespace rayset::raysets
