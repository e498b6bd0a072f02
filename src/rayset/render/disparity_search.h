#pragma once

#include <cstdint>

#include "rayset/render/field_rays.h"

namespace rayset::render {

// Disparity-searching interpolation (6.3.1, Fig. 6-9).
struct DisparitySearchOptions {
  // The rubber-sheet threshold t of 6.3.1, in units of the disparity δ of Eq. 6-10 with δ = 1
  // at the near end of the search range: two adjacent samples along an epipolar line whose
  // disparities differ by more than t · max_disparity lie on different objects, and no
  // intersection is computed between them. 0.1 as in 6.4.2.
  double threshold = 0.1;
  // Intersections found in different references less than this many pixels of disparity
  // behind the nearest one are the same point; their colours are averaged with the weights of
  // Eq. 6-4 (6.3.1: "two or more zero-crossing points have the same closeness").
  double coincidence_px = 1.0;

  // Throws InputError unless threshold > 0 and coincidence_px >= 0.
  void Check() const;
};

// Searches the ray in each reference for the first zero crossing of Eq. 6-13 (planar) /
// Eq. 6-16 (cylindrical), in the general form F_u(p) = σ_u(p) − σ_ray(p): the disparity the
// view's map holds at p minus the disparity, in that view, of the ray's point that projects to
// p. Walking from the near end of `range` one pixel at a time towards the vanishing point b_u,
// F goes from negative (the surface lies behind the ray's point) to non-negative where the ray
// meets the surface; the crossing is interpolated linearly between the two samples unless
// their disparities differ by more than the threshold. The nearest crossing over the
// references wins (each reference stops searching behind the best so far). Writes the colour
// (bilinear at the crossing in each coinciding reference) and returns true, or returns false
// when no intersection is found (a hole of Fig. 6-10).
bool DisparitySearchRay(const FieldRay& ray, const DisparityRange& range,
                        const DisparitySearchOptions& options, float* rgb);

// DisparitySearchRay for `count` rays of a row: found[x] says whether it wrote rgb[3x ... 3x+2]
// (0 for rays outside the field). The same results, bit for bit, faster than a call per ray:
// two rays are searched in lockstep, so that one's walks overlap the other's set-ups, and four
// references are set up at once in vectors where the CPU has AVX2.
void DisparitySearchRow(const FieldRay* rays, int count, const DisparityRange& range,
                        const DisparitySearchOptions& options, float* rgb, std::uint8_t* found);

}  // namespace rayset::render
