#pragma once

#include <cstdint>
#include <vector>

#include "rayset/stereo/cost_volume.h"
#include "rayset/stereo/reliability_dp.h"

namespace rayset::stereo {

struct PartnerMatches;

// Enforcing consistency through relaxation (§5.3) on one scanline of a rectified pair, whose two
// views share an image plane with the warping function w^{L,R}(x, d) = x − d. A match pairs two
// pixels of the same scanline, so the scanlines are independent problems, each solved while its
// costs are in the cache (MatchUnambiguous). Each iteration has three steps:
//  1. match suggestion: the reliability thresholding process (§5.2) on the scanline of both
//     views, the confirmed matches serving as ground control points;
//  2. match validation by the strong consistency constraint (Eq. 5-1): a match suggested in one
//     view is confirmed when the other view suggests the same match;
//  3. disparity-space update by the weak consistency constraint (Eq. 5-2): for every new match,
//     the matches that would occlude it (its inhibition zone: the same left or right pixel at a
//     larger disparity) become +inf, the matches it occludes (its occlusion zone: the same pixel
//     at a smaller disparity) cost the occlusion cost.
// Matches are only ever added, so the process converges.
//
// Step 3 writes nothing: a cell <p, j> of one view pairs p with one pixel of the other view, and
// only that pixel's match (its occlusion or inhibition zone) or p's own changes it. A matched p
// is a ground control point, whose costs the DP does not read, so the updated disparity space
// follows from the original costs and the other view's matches when it is needed.
//
// One object per thread: it keeps its work arrays from scanline to scanline.
class ScanlineRelaxation {
 public:
  struct Parameters {
    int width = 0, min_disparity = 0, num_disparities = 0;
    float cost_per_code = 1;  // of the 16-bit codes (ForEachQuantizedCostRow)
    // Also the cost of a right pixel's matches whose left pixel lies outside the image.
    float occlusion_cost = 0;
    int reliability_tolerance = 0;  // of ReliabilityDp::Solve
  };

  // Starts on a scanline without matches: `codes` holds its width × D costs as 16-bit codes in
  // the layout of CostVolume::row, and must stay valid while the scanline is relaxed.
  void Reset(const Parameters& parameters, const std::uint16_t* codes);

  // One iteration; returns the number of matches confirmed by it. Ranges between ground control
  // points in which nothing changed since the last iteration with the same parameters are not
  // solved again (their suggestions would be the same).
  int Iterate(float discontinuity_cost, float reliability_threshold);

  // A full solution of the left view: the minimum-cost path of the current disparity space, the
  // confirmed matches serving as ground control points; `reliability` receives R' of each value.
  void CompleteLeft(float discontinuity_cost, DisparityIndex* full, float* reliability);

  // Confirmed matches (G_L, G_R) as disparity indices, kNoDisparity elsewhere, and the
  // approximate reliability R' each had when it was confirmed.
  const std::vector<DisparityIndex>& left() const { return left_.matches; }
  const std::vector<DisparityIndex>& right() const { return right_.matches; }
  const std::vector<float>& left_reliability() const { return left_.reliability; }
  const std::vector<float>& right_reliability() const { return right_.reliability; }

 private:
  // One view's state on the scanline.
  struct View {
    std::vector<DisparityIndex> matches;
    int matched = 0;  // of the pixels
    // The matches as partners of the other view's pixels (PartnerMatches in relaxation.cc),
    // kept up to date as they are confirmed.
    std::vector<DisparityIndex> laid_out;
    std::vector<float> reliability;  // R' of each match when it was confirmed
    // Step 1's output for the current parameters: the best path and R', and which pixels'
    // costs or ground control changed since their range was last solved.
    std::vector<DisparityIndex> path;
    std::vector<float> path_reliability;
    // Where each pixel is solved alone (PixelByPixel): the cost of its runner-up
    // (BestTwoMatches).
    std::vector<float> runner_up;
    std::vector<std::uint8_t> changed;
  };
  // λ = 0, with a tolerance that FindBestTwoMatchesInOnePass allows: each pixel's suggestion
  // depends on its own costs only.
  bool PixelByPixel(float discontinuity_cost) const;
  // `view`'s matches as the partners of the other view's pixels: the right view's reversed.
  PartnerMatches Partners(const View& view, bool reversed) const;
  // Step 1 at λ = 0 before either view has a match, on the pixels that FindBestTwoCodesByPixel
  // (pixel_lanes_search.h) can take: whole vectors of them, for the right view those whose cells
  // all lie inside the row. Returns the first right pixel that it leaves to Suggest.
  int SuggestByPixelLanes();
  // Step 1 on one view: re-solves the changed ranges, or pixels.
  void Suggest(const std::uint16_t* codes, View& view, const View& other, bool reversed,
               float discontinuity_cost);
  // Step 3 pixel by pixel for a new match at index k: of the pixels first + step · j whose cell j
  // (in `codes`, the view's layout) changed, marks those whose best match or margin can change.
  void MarkAffected(View& view, const std::uint16_t* codes, int first, int step, int k) const;

  Parameters parameters_;
  const std::uint16_t* codes_ = nullptr;
  // The same costs in the right view's layout (SkewRow), skewed once per scanline (gathering
  // the diagonals on every iteration took as long as both DPs), from right pixel skewed_from_ on:
  // a scanline relaxed in one iteration at λ = 0 needs only the last few (SuggestByPixelLanes).
  std::vector<std::uint16_t> right_codes_;
  int skewed_from_ = 0;
  void SkewFrom(int first);  // skews right pixels [first, skewed_from_)
  View left_, right_;
  float last_discontinuity_cost_ = -1;
  float last_threshold_ = -1;
  // Work arrays.
  ReliabilityDp dp_;
  std::vector<float> costs_;               // a range's updated disparity space
  std::vector<int> pending_;               // pixels to solve at λ = 0
  std::vector<int> new_matches_;           // left pixels
  std::vector<std::uint16_t> transposed_;  // the codes, TransposeCodes
};

}  // namespace rayset::stereo
