#pragma once

#include <vector>

#include "rayset/core/image.h"
#include "rayset/core/ray.h"
#include "rayset/raysets/occm.h"

namespace rayset::raysets {

// One depth parallel image of the turntable capture of Section 4.1.2, for angle α_j: all rays
// travel along (cos(α_j − π/2), sin(α_j − π/2), 0) in the cylinder's frame (the object turned by
// −α_j before a fixed parallel-projection range scanner, or the scanner turned around it).
// The image plane is perpendicular to the rays, at `plane_distance_m` before the axis; image x
// runs along the camera's right (OpenCV convention, y down = −z), which is −(cos α_j, sin α_j):
// column c holds r = R − (c + 1/2) · 2R / N, row k holds v = height/2 − (k + 1/2) · height / V.
struct DepthParallelImage {
  // N × V linear RGB (3 channels) and depth (1 channel: distance from the image plane along the
  // ray; +inf where the ray hits nothing).
  ImageF color;
  ImageF depth;
  double plane_distance_m = 0;
};

// The world ray of pixel (c, k) of the parallel image for angle index j (the camera a scene
// renders the parallel image with); its origin lies on the image plane.
Ray DepthParallelRay(const OccmRayset& rayset, int j, int c, int k, double plane_distance_m);

// Section 4.1.2: the OCCM from M depth parallel images at the angles α_j, by re-indexing the
// pixels (column c of image j is mosaic N − 1 − c's column j) and moving the depth origin from
// the image plane to the cylinder (depth − plane_distance + √(R² − r²)); no resampling. What lies
// beyond the cylinder's far side is background: "no intersection", stored black. Throws
// InputError when the count or the image sizes do not match the rayset, or something is seen
// between the image plane and the cylinder (the object does not fit in it).
Occm OccmFromDepthParallelImages(const OccmRayset& rayset,
                                 const std::vector<DepthParallelImage>& images, int depth_bits);

}  // namespace rayset::raysets
