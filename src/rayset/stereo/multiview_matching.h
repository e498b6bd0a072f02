#pragma once

#include <cstdint>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/stereo/matching_cost.h"
#include "rayset/stereo/relaxation_schedule.h"
#include "rayset/stereo/view_warps.h"

namespace rayset::stereo {

// Multi-view stereo matching (§5.3.2) on views that share an image plane on a square lattice
// (a planar camera field, see view_warps.h). Every pair of adjacent views <s, t> (t right of or
// below s) has its own disparity space S_st, initialised with the pair's matching cost; each
// view thus takes part in N ≤ 4 pairs. Each iteration of the relaxation (§5.3):
//  1. suggestion: the reliability thresholding process (§5.2) on S_st for both views of every
//     pair, each view's matches serving as ground control points; only pixels whose whole
//     disparity range lies inside the other view of the pair are suggested (those within
//     d_max of its border are left to the view's other pairs and to projection);
//  2. validation: a match H suggested for pixel p of s through <s, t> is confirmed when t
//     suggests it too (strong consistency per pair, Eq. 5-1) and H occludes no existing or
//     suggested match of any view (weak consistency across all views, Eq. 5-2); H may be
//     occluded in other views;
//  3. projection: a confirmed H is added to every view u whose pixel q = w^{s,u}(p, d) has no
//     value yet, unless a match nearer than H is suggested at q (H is occluded there);
//  4. disparity-space update: for every match added to view u, in every pair of u, the matches
//     of the same pixel at larger disparities (its inhibition zone) become +inf, those at
//     smaller disparities (its occlusion zone) cost the occlusion cost.
// Stages with growing λ follow §5.3.1. Finally the pixels without a value are filled by median
// filtering under weak consistency: each takes the median of the values around it, or the
// largest smaller one that occludes no match of another view.
struct MultiviewMatchingOptions {
  // The matching cost of every pair; the disparity range is in pixels between horizontally
  // adjacent views (vertical pairs use the same range: the lattice is square). The census term
  // over an 11 × 3 window (taller ones fatten the tops of objects) with the two-view colour
  // term; on the scene module's 4 × 4 field the matches had 0.65–1.33 % error against 1.9–3.3 %
  // with the colour-only cost (truncation 20) used before, and have 0.37–0.68 % with the
  // full-range rule of step 1 (docs/stereo.md).
  MatchingCostOptions cost{
      .min_disparity = 0, .max_disparity = 31, .census_radius_x = 5, .census_radius_y = 1};
  // §5.4.2's schedule (λ = 0, 1, 2, threshold 2) with exact R' (tolerance 0) and occlusion
  // cost 4, as in two-view matching. The maps are for rendering, where a disparity one pixel off
  // blurs the view: before the full-range rule of step 1, tolerance 1 (and no box) took the
  // matches' error on the scene module's field down to 0.34–0.91 % (|d − gt| > 1), but the
  // combined camera-field rendering from them lost 0.3 dB there and 1.9 dB on the POV-Ray field
  // (docs/stereo.md). The converged fraction counts the pixels of all views.
  RelaxationSchedule schedule;
  // Pairs with the views above and below as well as those left and right (§5.4.3 uses the four
  // neighbours of the centre view). Off by default: on the scene module's field the top–bottom
  // pairs raised the error of the matches from 0.65–1.33 % to 1.4–2.5 % (before the full-range
  // rule; the slanted, periodic floor and the diagonal stripes of the box are ambiguous along
  // image columns).
  bool vertical_pairs = false;
  // Fill the pixels without a value (§5.3.2, median filtering under weak consistency).
  bool fill = true;
  // Radius of the median filter's square window.
  int fill_radius = 2;

  // Throws InputError for a bad schedule (RelaxationSchedule::Check), a negative fill radius,
  // or a disparity range the views cannot hold.
  void Check(int width, int height) const;
};

struct MultiviewResult {
  // Per view, in pixels (+inf: no value): the matches of the relaxation (G_s), and the output
  // (the matches, filled when `fill` is set).
  std::vector<ImageF> matched_px;
  std::vector<ImageF> disparity_px;
  // `matches` counts the matches of all views after each stage.
  std::vector<StageReport> stages;
  int num_pairs = 0;
};

// `images` are the views in the order of `warps`, all of its size and of one channel count.
// Throws InputError for mismatched images or when no two views are adjacent.
MultiviewResult MatchMultiview(const std::vector<ImageU8>& images, const ViewWarps& warps,
                               const MultiviewMatchingOptions& options);

}  // namespace rayset::stereo
