#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/render/camera_field_views.h"
#include "rayset/stereo/disparity_range.h"
#include "rayset/stereo/multiview_matching.h"
#include "rayset/stereo/unambiguous_matching.h"

namespace rayset::render {

// Disparity maps for every view of a camera field from the project's own matching (chapter 5),
// in the field's convention d = f_x · b / z (camera_field_views.h), what `rayset mvs` writes and
// `rayset render` computes when a field has none:
//  * a planar field by multi-view matching (§5.3.2) on the lattice its cameras form;
//  * a cylindrical field pair by pair: every two horizontally adjacent cameras (the last and the
//    first too, on a full turn) are rectified (both turned about their centres to look
//    perpendicular to their baseline, one image plane), matched by dense two-view matching
//    (unambiguous_matching.h) both ways (the right view as the left of the mirrored pair), and
//    each view's pixels read their disparity from the rectified maps, as a depth along the
//    view's own axis. A view takes the values of the pair to its right and of the pair to its
//    left where they agree within a pixel (their mean), else the farther of them: a pixel
//    occluded in one neighbour is seen by the other, and the dense fill of the occluding pair
//    gives it a nearer, wrong value less often than a farther one.
// The range searched comes from the data unless it is given (stereo/disparity_range.h).
struct FieldDisparityOptions {
  // Planar fields: the matching, with its cost's range for the ends not taken from
  // the data.
  stereo::MultiviewMatchingOptions multiview;
  // Cylindrical fields: the two-view matching of each rectified pair (its range is set as for
  // the multi-view matching).
  stereo::DenseMatchingOptions pairs;
  // Each end of the range from sparse matches between neighbouring views
  // (stereo/disparity_range.h) instead of multiview.cost's.
  bool auto_min_disparity = true;
  bool auto_max_disparity = true;
  stereo::DisparityRangeOptions range;
  // Pairs whose sparse matches give the range, spread over the field, at most.
  int range_pairs = 8;

  // Throws InputError for bad matching or range options.
  void Check() const;
};

struct FieldDisparities {
  // Per view, in the order of field.views(): the values, and those of confirmed matches only
  // (the rest +inf).
  std::vector<ImageF> disparity_px;
  std::vector<ImageF> matched_px;
  // The range searched, and how it was found when it came from the data.
  int min_disparity = 0;
  int max_disparity = 0;
  std::optional<stereo::DisparityRangeEstimate> estimate;
  // Planar fields: the stages of the relaxation over all views.
  std::vector<stereo::StageReport> stages;
  int num_pairs = 0;
  // Warning lines (matches piling up at an end of the range), for the user.
  std::vector<std::string> warnings;
};

// The range the sparse matches between the field's neighbouring views give (planar: adjacent
// views; cylindrical: rectified adjacent pairs), at most options.range_pairs of them. Throws
// InputError when the views have too little texture.
stereo::DisparityRangeEstimate EstimateFieldDisparityRange(const CameraField& field,
                                                           const FieldDisparityOptions& options);

// `options` with both ends of the range fixed: those to come from the data as
// EstimateFieldDisparityRange finds them (stored in `estimate` when not null). Throws as that,
// and for a field the matching cannot take (as ComputeFieldDisparities), before any matching.
FieldDisparityOptions ResolveFieldDisparityRange(
    const CameraField& field, const FieldDisparityOptions& options,
    std::optional<stereo::DisparityRangeEstimate>* estimate = nullptr);

// Throws InputError for a field that the matching cannot take (a planar field whose cameras are
// not an exact square lattice of parallel, identical cameras, a range wider than the views, a
// single view), or, with an end of the range from the data, views with too little texture to tell
// the range. Shows progress as `progress_label` when non-empty.
FieldDisparities ComputeFieldDisparities(const CameraField& field,
                                         const FieldDisparityOptions& options,
                                         const char* progress_label = "");

}  // namespace rayset::render
