#include "rayset/stereo/relaxation.h"

#include <algorithm>
#include <array>
#include <experimental/simd>
#include <limits>

#include "rayset/stereo/best_two_matches.h"
#include "rayset/stereo/pixel_lanes_search.h"
#include "rayset/stereo/reliability_dp.h"

namespace rayset::stereo {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

namespace stdx = std::experimental;
using FloatV = stdx::native_simd<float>;
constexpr int kLanes = int(FloatV::size());

// One view's matches on a scanline (View::laid_out), laid out so that the partners of pixel p of
// the other view, at disparity indices j = 0 .. D − 1, sit at [base + step · p + j]: left pixel
// q + d_min + j for right pixel q (as they are, step +1), right pixel x − d_min − j for left
// pixel x (reversed, step −1). Partners beyond the row are kOutside (a left pixel past the right
// border: the match costs the occlusion cost) or kNoDisparity (a right pixel before the left
// border: the cost volume gives such matches the largest pixel cost).
constexpr DisparityIndex kOutside = -2;
}  // namespace

struct PartnerMatches {
  const DisparityIndex* matches;
  int base, step;
};

namespace {

// The disparity space as step 3 has updated it, decoded to floats: where cell <p, j>'s partner
// has a match k, the cell lies in its occlusion zone (j < k: the occlusion cost) or its
// inhibition zone (j > k: forbidden).
struct CostUpdate {
  float cost_per_code, occlusion_cost;

  // Cells j .. j + kLanes − 1 of a pixel, given its codes `c` and its partners' matches `k`
  // from j, and j as floats in `index`.
  [[gnu::always_inline]] FloatV Lanes(const std::uint16_t* c, const DisparityIndex* k,
                                      const FloatV& index) const {
    FloatV cost = FloatV(c, stdx::element_aligned) * cost_per_code;
    const FloatV match(k, stdx::element_aligned);
    const auto matched = match >= 0.0f;
    stdx::where((matched && index < match) || match == float(kOutside), cost) = occlusion_cost;
    stdx::where(matched && index > match, cost) = kInf;
    return cost;
  }
  // The same where no partner has a match: the codes, occluded from index `outside_from` on
  // (partners past the right border, kOutside).
  [[gnu::always_inline]] FloatV UnmatchedLanes(const std::uint16_t* c, const FloatV& index,
                                               const FloatV& outside_from) const {
    FloatV cost = FloatV(c, stdx::element_aligned) * cost_per_code;
    stdx::where(index >= outside_from, cost) = occlusion_cost;
    return cost;
  }
  float Cell(std::uint16_t c, DisparityIndex k, int j) const {
    const bool matched = k >= 0;
    return matched && j > k                      ? kInf
           : (matched && j < k) || k == kOutside ? occlusion_cost
                                                 : float(c) * cost_per_code;
  }
};

const FloatV kLane([](int i) { return float(i); });

// The updated costs of pixels [begin, end) of a scanline. Of a ground control point only the
// cell of its match is written, the only one the DP reads.
void UpdatedCosts(const std::uint16_t* codes, const CostUpdate& update, int begin, int end,
                  int num_d, PartnerMatches partners, const DisparityIndex* ground_control,
                  float* out) {
  for (int p = begin; p < end; ++p) {
    const std::uint16_t* c = codes + std::size_t(p) * num_d;
    // Ranges are short once matches split the scanlines, too short for the hardware to see a
    // stream: ask for the costs four pixels ahead.
    for (int i = 0; i < num_d; i += 32) __builtin_prefetch(c + 4 * num_d + i);
    float* o = out + std::size_t(p - begin) * num_d;
    if (const DisparityIndex g = ground_control[p]; g != kNoDisparity) {
      o[g] = float(c[g]) * update.cost_per_code;
      continue;
    }
    const DisparityIndex* k = partners.matches + partners.base + partners.step * p;
    int j = 0;
    FloatV index = kLane;  // j as floats, stepped rather than converted (a false dependency)
    for (; j + kLanes <= num_d; j += kLanes, index += float(kLanes))
      update.Lanes(c + j, k + j, index).copy_to(o + j, stdx::element_aligned);
    for (; j < num_d; ++j) o[j] = update.Cell(c[j], k[j], j);
  }
}

// BestTwoMatches of the updated costs of `Pixels` pixels pixels[0 ..], computed as they are read
// (FindBestTwoMatchesInOnePass). `unmatched` says that the other view has no match yet: then the
// costs are the codes, and the partners matter only where they lie past the right border
// (kOutside), from index `outside` of pixel 0 on, moving by −step per pixel.
template <int Pixels>
std::array<BestTwoMatches, Pixels> UpdatedBestTwoMatches(const std::uint16_t* codes,
                                                         const CostUpdate& update,
                                                         const int* pixels, int num_d,
                                                         PartnerMatches partners, bool unmatched,
                                                         int outside, int tolerance) {
  std::array<const std::uint16_t*, Pixels> c;
  std::array<const DisparityIndex*, Pixels> k;
  std::array<FloatV, Pixels> outside_from;
  for (int n = 0; n < Pixels; ++n) {
    c[n] = codes + std::size_t(pixels[n]) * num_d;
    k[n] = partners.matches + partners.base + partners.step * pixels[n];
    outside_from[n] = float(outside - partners.step * pixels[n]);
  }
  return FindBestTwoMatchesInOnePass<Pixels>(
      [&](int n, int j) __attribute__((always_inline)) {
        const FloatV index = kLane + float(j);
        if (j + kLanes > num_d) {
          FloatV cost(kInf);
          for (int i = 0; j + i < num_d; ++i)
            cost[i] = update.Cell(c[n][j + i], k[n][j + i], j + i);
          return cost;
        }
        return unmatched ? update.UnmatchedLanes(c[n] + j, index, outside_from[n])
                         : update.Lanes(c[n] + j, k[n] + j, index);
      },
      num_d, tolerance);
}

// Step 1 on one view's scanline: re-solves each range between neighbouring ground control points
// (or the ends) that holds a changed pixel and a pixel that is not one; the others keep their
// path and R', which the DP would give again (ReliabilityDp::Solve), and ground control points
// need none. Clears `changed`. Changed ranges less than kMergeGap pixels apart are solved in one
// call, the unchanged ones between them again: the results are the same, and once matches have
// split the scanline most ranges are a few pixels long, too short to pay for a call each; but a
// run of ground control points between them costs more than a call (Aloe: 4 better than 2 or 16).
constexpr int kMergeGap = 4;
void SolveChangedRanges(ReliabilityDp& dp, std::vector<float>& costs, const std::uint16_t* codes,
                        const CostUpdate& update, int width, int num_d, PartnerMatches partners,
                        float discontinuity_cost, const DisparityIndex* ground_control,
                        int tolerance, std::uint8_t* changed, DisparityIndex* path,
                        float* reliability) {
  int span_begin = -1, span_end = -1;  // the changed ranges [span_begin, span_end) not solved yet
  const auto solve_span = [&] {
    if (span_begin < 0) return;
    const int length = span_end - span_begin;
    costs.resize(std::size_t(length) * num_d);
    UpdatedCosts(codes, update, span_begin, span_end, num_d, partners, ground_control,
                 costs.data());
    dp.Solve(costs.data(), length, num_d, discontinuity_cost, ground_control + span_begin,
             path + span_begin, reliability + span_begin, tolerance);
    span_begin = -1;
  };
  for (int a = 0;;) {
    int b = a + 1;  // the next ground control point, or width
    while (b < width && ground_control[b] == kNoDisparity) ++b;
    const int end = std::min(b + 1, width);
    // A range of ground control points alone has no suggestion to give.
    const bool inside = b > a + 1 || ground_control[a] == kNoDisparity;
    if (inside && std::find(changed + a, changed + end, 1) != changed + end) {
      if (span_begin < 0 || a - span_end >= kMergeGap) {
        solve_span();
        span_begin = a;
      }
      span_end = end;
    }
    if (b >= width - 1) break;
    a = b;
  }
  solve_span();
  std::fill(changed, changed + width, 0);
}

// Marks pixels [begin, end) of a scanline as changed, clipped to the row.
void MarkChanged(std::uint8_t* changed, int width, int begin, int end) {
  std::fill(changed + std::max(begin, 0), changed + std::min(end, width), 1);
}
}  // namespace

PartnerMatches ScanlineRelaxation::Partners(const View& view, bool reversed) const {
  const Parameters& p = parameters_;
  return reversed ? PartnerMatches{view.laid_out.data(), p.width - 1 + p.min_disparity, -1}
                  : PartnerMatches{view.laid_out.data(), p.min_disparity, 1};
}

void ScanlineRelaxation::Reset(const Parameters& parameters, const std::uint16_t* codes) {
  parameters_ = parameters;
  codes_ = codes;
  const int width = parameters.width, num_d = parameters.num_disparities;
  right_codes_.resize(std::size_t(width) * num_d);
  skewed_from_ = width;
  const std::size_t laid_out = std::size_t(width + parameters.min_disparity + num_d);
  right_.laid_out.assign(laid_out, kNoDisparity);
  left_.laid_out.assign(laid_out, kOutside);
  std::fill_n(left_.laid_out.begin(), width, kNoDisparity);
  for (View* view : {&left_, &right_}) {
    view->matched = 0;
    view->matches.assign(width, kNoDisparity);
    view->reliability.assign(width, kInf);
    view->path.resize(width);
    view->path_reliability.resize(width);
    view->runner_up.resize(width);
    view->changed.assign(width, 1);
  }
  last_discontinuity_cost_ = last_threshold_ = -1;
}

void ScanlineRelaxation::SkewFrom(int first) {
  if (first >= skewed_from_) return;
  const Parameters& p = parameters_;
  // Beyond the row: see PartnerMatches.
  SkewRow(codes_, p.width, p.min_disparity, p.num_disparities, std::uint16_t(0),
          right_codes_.data(), first, skewed_from_);
  skewed_from_ = first;
}

int ScanlineRelaxation::SuggestByPixelLanes() {
  const Parameters& p = parameters_;
  const int lanes = int(PixelLanes::size()), num_d = p.num_disparities;
  const std::size_t pitch = std::size_t(p.width);
  transposed_.resize(pitch * num_d);
  TransposeCodes(codes_, p.width, num_d, pitch, transposed_.data());
  // Whole vectors of pixels [0, end), which Suggest then skips.
  const auto search = [&](View& view, int offset, int slope, int end) {
    const int whole = std::max(end, 0) / lanes * lanes;
    FindBestTwoCodesByPixel(transposed_.data(), pitch, offset, slope, 0, whole, num_d,
                            p.reliability_tolerance, p.cost_per_code, view.path.data(),
                            view.path_reliability.data(), view.runner_up.data());
    std::fill_n(view.changed.begin(), whole, 0);
    return whole;
  };
  search(left_, 0, 0, p.width);
  // Right pixel q's cells lie inside the row for q + d_min + D − 1 < W.
  return search(right_, p.min_disparity, 1, p.width - p.min_disparity - num_d + 1);
}

bool ScanlineRelaxation::PixelByPixel(float discontinuity_cost) const {
  return discontinuity_cost == 0 && 2 * parameters_.reliability_tolerance + 1 <= kLanes;
}

void ScanlineRelaxation::Suggest(const std::uint16_t* codes, View& view, const View& other,
                                 bool reversed, float discontinuity_cost) {
  const Parameters& p = parameters_;
  const CostUpdate update{p.cost_per_code, p.occlusion_cost};
  const PartnerMatches partners = Partners(other, reversed);
  if (!PixelByPixel(discontinuity_cost)) {
    SolveChangedRanges(dp_, costs_, codes, update, p.width, p.num_disparities, partners,
                       discontinuity_cost, view.matches.data(), p.reliability_tolerance,
                       view.changed.data(), view.path.data(), view.path_reliability.data());
    return;
  }
  // λ = 0 (ReliabilityDp::Solve): each pixel's suggestion is its own best match and margin,
  // eight pixels at a time.
  pending_.clear();
  for (int x = 0; x < p.width; ++x) {
    if (view.changed[x] && view.matches[x] == kNoDisparity) pending_.push_back(x);
    view.changed[x] = 0;
  }
  // Partners past the right border: left pixel q + d_min + j ≥ W of right pixel q.
  const bool unmatched = other.matched == 0;
  const int outside = reversed ? std::numeric_limits<int>::max() / 2 : p.width - p.min_disparity;
  const auto suggest = [&]<int Pixels>(const int* pixels) {
    const std::array<BestTwoMatches, Pixels> found =
        UpdatedBestTwoMatches<Pixels>(codes, update, pixels, p.num_disparities, partners, unmatched,
                                      outside, p.reliability_tolerance);
    for (int n = 0; n < Pixels; ++n) {
      const int x = pixels[n];
      view.path[x] = DisparityIndex(std::max(found[n].best, 0));
      view.path_reliability[x] = found[n].margin();
      view.runner_up[x] = found[n].runner_up;
    }
  };
  std::size_t i = 0;
  for (; i + 8 <= pending_.size(); i += 8) suggest.operator()<8>(pending_.data() + i);
  for (; i < pending_.size(); ++i) suggest.operator()<1>(pending_.data() + i);
}

void ScanlineRelaxation::MarkAffected(View& view, const std::uint16_t* codes, int first, int step,
                                      int k) const {
  const Parameters& p = parameters_;
  const int num_d = p.num_disparities;
  // The j whose pixel lies in the row. Marks on matched pixels, the new one included, are
  // harmless (Suggest skips them), and the loop has no branch to mispredict.
  const int j_begin = std::max(0, step > 0 ? -first : first - p.width + 1);
  const int j_end = std::min(num_d, step > 0 ? p.width - first : first + 1);
  // Locals, so that the byte stores do not make the compiler reload the arrays.
  const DisparityIndex* path = view.path.data();
  const float* margin = view.path_reliability.data();  // −inf: every match forbidden
  const float* runner_up = view.runner_up.data();
  std::uint8_t* changed = view.changed.data();
  const float per_code = p.cost_per_code, occlusion = p.occlusion_cost;
  const int tolerance = p.reliability_tolerance;
  for (int j = j_begin; j < j_end; ++j) {
    const int x = first + step * j;
    const float before = float(codes[std::size_t(x) * num_d + j]) * per_code;
    const float after = j > k ? kInf : occlusion;
    const int best = path[x];
    // A lower cost matters where it reaches the runner-up; a higher one where the cell was the
    // best match or could have been the runner-up. Ties count as changes.
    const bool lower = after < before;
    const bool affected = !(margin[x] > -kInf) | (j == best) | (lower & (after <= runner_up[x])) |
                          (!lower & (before <= runner_up[x]) & (std::abs(j - best) > tolerance));
    changed[x] |= std::uint8_t(affected);
  }
}

int ScanlineRelaxation::Iterate(float discontinuity_cost, float reliability_threshold) {
  if (discontinuity_cost != last_discontinuity_cost_ || reliability_threshold != last_threshold_) {
    std::fill(left_.changed.begin(), left_.changed.end(), 1);
    std::fill(right_.changed.begin(), right_.changed.end(), 1);
  }
  last_discontinuity_cost_ = discontinuity_cost;
  last_threshold_ = reliability_threshold;
  const int width = parameters_.width, num_d = parameters_.num_disparities;
  const int d_min = parameters_.min_disparity;

  // Step 1: suggestions in the left view, then in the right view, whose pixel q at index k is
  // left pixel q + d_k. Before either view has a match, each pixel's costs at λ = 0 are its codes.
  const bool codes_only =
      PixelByPixel(discontinuity_cost) && left_.matched == 0 && right_.matched == 0;
  const int right_left_over = codes_only ? SuggestByPixelLanes() : 0;
  Suggest(codes_, left_, right_, true, discontinuity_cost);
  SkewFrom(right_left_over);
  Suggest(right_codes_.data(), right_, left_, false, discontinuity_cost);

  // Step 2: strong consistency. A new left match <x, k> is confirmed when the right pixel
  // q = x − d_k suggests the same match; confirmed pixels are ground control points already.
  new_matches_.clear();
  for (int x = 0; x < width; ++x) {
    if (left_.matches[x] != kNoDisparity || left_.path_reliability[x] < reliability_threshold)
      continue;
    const int k = left_.path[x];
    const int q = x - d_min - k;
    if (q < 0 || right_.matches[q] != kNoDisparity ||
        right_.path_reliability[q] < reliability_threshold || right_.path[q] != k)
      continue;
    new_matches_.push_back(x);
  }
  // Checking a match's 2 D cells one by one costs about as much as solving 2 D / 16 pixels
  // again: only where matches are few is it worth it.
  const bool mark_affected =
      PixelByPixel(discontinuity_cost) && 16 * new_matches_.size() <= std::size_t(width);
  if (mark_affected) SkewFrom(0);
  for (const int x : new_matches_) {
    const int k = left_.path[x], q = x - d_min - k;
    left_.matches[x] = right_.matches[q] = DisparityIndex(k);
    left_.laid_out[x] = right_.laid_out[width - 1 - q] = DisparityIndex(k);
    ++left_.matched;
    ++right_.matched;
    left_.reliability[x] = left_.path_reliability[x];
    right_.reliability[q] = right_.path_reliability[q];
    // Step 3: the cells whose partner is q (left pixel x − k + j at index j) or x (right pixel
    // q + k − j) change; UpdatedCosts gives them. Where each pixel solves alone, only the pixels
    // whose suggestion they can change need solving again.
    if (mark_affected) {
      MarkAffected(left_, codes_, x - k, 1, k);
      MarkAffected(right_, right_codes_.data(), q + k, -1, k);
    } else {
      MarkChanged(left_.changed.data(), width, x - k, x - k + num_d);
      MarkChanged(right_.changed.data(), width, q + k - num_d + 1, q + k + 1);
    }
  }
  return int(new_matches_.size());
}

void ScanlineRelaxation::CompleteLeft(float discontinuity_cost, DisparityIndex* full,
                                      float* reliability) {
  const Parameters& p = parameters_;
  const PartnerMatches partners = Partners(right_, true);
  costs_.resize(std::size_t(p.width) * p.num_disparities);
  UpdatedCosts(codes_, CostUpdate{p.cost_per_code, p.occlusion_cost}, 0, p.width, p.num_disparities,
               partners, left_.matches.data(), costs_.data());
  dp_.Solve(costs_.data(), p.width, p.num_disparities, discontinuity_cost, left_.matches.data(),
            full, reliability, p.reliability_tolerance);
}

}  // namespace rayset::stereo
