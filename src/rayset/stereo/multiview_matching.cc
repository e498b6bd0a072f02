#include "rayset/stereo/multiview_matching.h"

#include <algorithm>
#include <array>
#include <limits>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/stereo/disparity_index_image.h"
#include "rayset/stereo/reliability_dp.h"

namespace rayset::stereo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

ImageU8 Transposed(const ImageU8& image) {
  ImageU8 out(image.height(), image.width(), image.channels());
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      std::copy(image.pixel(x, y), image.pixel(x, y) + image.channels(), out.pixel(y, x));
  return out;
}

// A pair of adjacent views: w^{a,b}(p, d) = p − d · e, e = (1, 0) (b right of a) or (0, 1)
// (b below a; then the pair's scanlines are image columns and its disparity space is built on
// the transposed images). Pair coordinates (column c, row r) are view pixel (c, r), or (r, c)
// when transposed.
struct StereoPair {
  int a = 0, b = 0;
  bool transposed = false;
  CostVolume space;
  std::vector<std::uint8_t> row_changed;
  // The reliable suggestions of the last iteration for a's and b's pixels (view coordinates).
  DisparityIndexImage suggest_a, suggest_b;

  PixelIndex ViewPixel(int c, int r) const {
    return transposed ? PixelIndex{r, c} : PixelIndex{c, r};
  }
};

struct RowWorkspace {
  ReliabilityDp dp;
  std::vector<float> b_costs, rel_a, rel_b;
  std::vector<DisparityIndex> gcp_a, gcp_b, path_a, path_b;
};

class MultiviewRelaxation {
 public:
  MultiviewRelaxation(const std::vector<ImageU8>& images, const ViewWarps& warps,
                      const MultiviewMatchingOptions& options)
      : warps_(warps), options_(options) {
    const int n = warps.num_views();
    for (int s = 0; s < n; ++s) {
      matches_.emplace_back(warps.width(), warps.height(), 1, kNoDisparity);
      min_suggest_.emplace_back(warps.width(), warps.height(), 1, kNoDisparity);
      max_suggest_.emplace_back(warps.width(), warps.height(), 1, kNoDisparity);
      pairs_of_.emplace_back();
    }
    for (int s = 0; s < n; ++s)
      for (int t = 0; t < n; ++t) {
        const int dx = warps.position(t)[0] - warps.position(s)[0];
        const int dy = warps.position(t)[1] - warps.position(s)[1];
        const bool right = dx == 1 && dy == 0, below = dx == 0 && dy == 1;
        if (!right && !(below && options.vertical_pairs)) continue;
        StereoPair pair;
        pair.a = s;
        pair.b = t;
        pair.transposed = below;
        pair.space =
            below ? ComputeMatchingCost(Transposed(images[s]), Transposed(images[t]), options.cost)
                  : ComputeMatchingCost(images[s], images[t], options.cost);
        pair.row_changed.assign(pair.space.height(), 1);
        pair.suggest_a = DisparityIndexImage(warps.width(), warps.height(), 1, kNoDisparity);
        pair.suggest_b = DisparityIndexImage(warps.width(), warps.height(), 1, kNoDisparity);
        pairs_of_[s].push_back(int(pairs_.size()));
        pairs_of_[t].push_back(int(pairs_.size()));
        pairs_.push_back(std::move(pair));
      }
    CheckInput(!pairs_.empty(), "no two of the {} views are adjacent on the lattice", n);
  }

  int num_pairs() const { return int(pairs_.size()); }
  const std::vector<DisparityIndexImage>& matches() const { return matches_; }

  // One iteration (steps 1–4); returns the number of matches confirmed through a pair.
  std::int64_t Iterate(float discontinuity_cost) {
    if (discontinuity_cost != last_discontinuity_cost_)
      for (StereoPair& pair : pairs_)
        std::fill(pair.row_changed.begin(), pair.row_changed.end(), 1);
    last_discontinuity_cost_ = discontinuity_cost;
    Suggest(discontinuity_cost);
    return ValidateAndProject();
  }

  std::int64_t CountMatches() const {
    std::int64_t n = 0;
    for (const DisparityIndexImage& m : matches_)
      for (int y = 0; y < m.height(); ++y)
        for (int x = 0; x < m.width(); ++x) n += m.at(x, y) != kNoDisparity;
    return n;
  }

 private:
  // Step 1 on every changed row of every pair, then the smallest and largest suggestion of
  // each pixel over the pairs of its view.
  void Suggest(float discontinuity_cost) {
    std::vector<std::array<int, 2>> work;
    for (int i = 0; i < num_pairs(); ++i)
      for (int r = 0; r < pairs_[i].space.height(); ++r)
        if (pairs_[i].row_changed[r]) work.push_back({i, r});
    ParallelFor(0, std::int64_t(work.size()), [&](std::int64_t w) {
      SuggestRow(pairs_[work[w][0]], work[w][1], discontinuity_cost);
      pairs_[work[w][0]].row_changed[work[w][1]] = 0;
    });
    ParallelFor(0, warps_.num_views(), [&](std::int64_t s) {
      DisparityIndexImage& lo = min_suggest_[s];
      DisparityIndexImage& hi = max_suggest_[s];
      lo.Fill(kNoDisparity);
      hi.Fill(kNoDisparity);
      for (const int i : pairs_of_[s]) {
        const DisparityIndexImage& suggest =
            pairs_[i].a == s ? pairs_[i].suggest_a : pairs_[i].suggest_b;
        for (int y = 0; y < lo.height(); ++y)
          for (int x = 0; x < lo.width(); ++x) {
            const DisparityIndex k = suggest.at(x, y);
            if (k == kNoDisparity) continue;
            if (lo.at(x, y) == kNoDisparity || k < lo.at(x, y)) lo.at(x, y) = k;
            if (k > hi.at(x, y)) hi.at(x, y) = k;
          }
      }
    });
  }

  void SuggestRow(StereoPair& pair, int r, float discontinuity_cost) {
    thread_local RowWorkspace ws;
    const int length = pair.space.width(), num_d = pair.space.num_disparities();
    const float* row = pair.space.row(r);
    for (auto* v : {&ws.gcp_a, &ws.gcp_b, &ws.path_a, &ws.path_b}) v->resize(length);
    ws.rel_a.resize(length);
    ws.rel_b.resize(length);
    for (int c = 0; c < length; ++c) {
      const PixelIndex p = pair.ViewPixel(c, r);
      ws.gcp_a[c] = matches_[pair.a].at(p[0], p[1]);
      ws.gcp_b[c] = matches_[pair.b].at(p[0], p[1]);
    }
    ws.dp.Solve(row, length, num_d, discontinuity_cost, ws.gcp_a.data(), ws.path_a.data(),
                ws.rel_a.data(), options_.schedule.reliability_tolerance);
    // View b reads the same disparity space skewed: its pixel c at index k is a's c + d_k.
    ws.b_costs.resize(pair.space.row_size());
    pair.space.SkewedRow(r, options_.schedule.occlusion_cost, ws.b_costs.data());
    ws.dp.Solve(ws.b_costs.data(), length, num_d, discontinuity_cost, ws.gcp_b.data(),
                ws.path_b.data(), ws.rel_b.data(), options_.schedule.reliability_tolerance);
    const float threshold = options_.schedule.reliability_threshold;
    // A pixel whose range reaches past the other view's border is not suggested: where its true
    // match lies outside, the DP finds the best match inside, and on the scene module's field
    // such matches made up half the errors of the outer views (docs/stereo.md).
    const int d_max = pair.space.max_disparity();
    for (int c = 0; c < length; ++c) {
      const PixelIndex p = pair.ViewPixel(c, r);
      const bool full_range_a = c >= d_max, full_range_b = c + d_max < length;
      pair.suggest_a.at(p[0], p[1]) =
          full_range_a && ws.gcp_a[c] == kNoDisparity && ws.rel_a[c] >= threshold ? ws.path_a[c]
                                                                                  : kNoDisparity;
      pair.suggest_b.at(p[0], p[1]) =
          full_range_b && ws.gcp_b[c] == kNoDisparity && ws.rel_b[c] >= threshold ? ws.path_b[c]
                                                                                  : kNoDisparity;
    }
  }

  // Steps 2–4, in a fixed order of pairs and pixels, each confirmation seeing the earlier ones.
  std::int64_t ValidateAndProject() {
    const int n = warps_.num_views();
    const int d_min = options_.cost.min_disparity;
    std::int64_t confirmed = 0;
    std::vector<PixelIndex> q(n);
    for (const StereoPair& pair : pairs_)
      for (int y = 0; y < warps_.height(); ++y)
        for (int x = 0; x < warps_.width(); ++x) {
          const DisparityIndex k = pair.suggest_a.at(x, y);
          if (k == kNoDisparity || matches_[pair.a].at(x, y) != kNoDisparity) continue;
          const int d = d_min + k;
          for (int u = 0; u < n; ++u) q[u] = warps_.Warp(pair.a, u, x, y, d);
          // Strong consistency in the pair: b suggests (or already holds) the same match.
          const PixelIndex& qb = q[pair.b];
          if (!warps_.Inside(qb) || pair.suggest_b.at(qb[0], qb[1]) != k) continue;
          const DisparityIndex held_b = matches_[pair.b].at(qb[0], qb[1]);
          if (held_b != kNoDisparity && held_b != k) continue;
          // Weak consistency across all views: H occludes no match held or suggested.
          bool occludes = false;
          for (int u = 0; u < n && !occludes; ++u) {
            if (!warps_.Inside(q[u])) continue;
            const DisparityIndex held = matches_[u].at(q[u][0], q[u][1]);
            const DisparityIndex lo = min_suggest_[u].at(q[u][0], q[u][1]);
            occludes = (held != kNoDisparity && held < k) || (lo != kNoDisparity && lo < k);
          }
          if (occludes) continue;
          ++confirmed;
          // Projection into every view that sees H (no nearer match suggested there).
          for (int u = 0; u < n; ++u) {
            if (!warps_.Inside(q[u]) || matches_[u].at(q[u][0], q[u][1]) != kNoDisparity) continue;
            if (u != pair.a && u != pair.b && max_suggest_[u].at(q[u][0], q[u][1]) > k) continue;
            AddMatch(u, q[u], k);
          }
        }
    return confirmed;
  }

  // Step 4 for a match <q, k> added to view u, in every pair of u.
  void AddMatch(int u, const PixelIndex& q, DisparityIndex k) {
    matches_[u].at(q[0], q[1]) = k;
    for (const int i : pairs_of_[u]) {
      StereoPair& pair = pairs_[i];
      const int c = pair.transposed ? q[1] : q[0], r = pair.transposed ? q[0] : q[1];
      pair.row_changed[r] = 1;
      const int length = pair.space.width(), num_d = pair.space.num_disparities();
      const int d_min = pair.space.min_disparity();
      float* row = pair.space.row(r);
      const bool side_a = pair.a == u;
      for (int j = 0; j < num_d; ++j) {
        if (j == k) continue;
        const int ca = side_a ? c : c + d_min + j;  // the cell of u's pixel c at index j
        if (ca >= length) continue;
        float& cell = row[std::size_t(ca) * num_d + j];
        cell = j > k ? kInf : (cell < kInf ? options_.schedule.occlusion_cost : kInf);
      }
    }
  }

  const ViewWarps& warps_;
  const MultiviewMatchingOptions& options_;
  std::vector<StereoPair> pairs_;
  std::vector<std::vector<int>> pairs_of_;
  std::vector<DisparityIndexImage> matches_, min_suggest_, max_suggest_;
  float last_discontinuity_cost_ = -1;
};

// Median filtering under weak consistency: pass after pass, every pixel without a value that has
// values in its window takes their median, or the largest smaller value whose point occludes no
// match of another view (the smallest value when none qualifies), until no pixel changes.
std::vector<DisparityIndexImage> FillMedian(const std::vector<DisparityIndexImage>& matches,
                                            const ViewWarps& warps, int d_min, int radius) {
  std::vector<DisparityIndexImage> filled(matches.size());
  ParallelFor(0, warps.num_views(), [&](std::int64_t s) {
    DisparityIndexImage current = matches[s].Clone();
    std::vector<DisparityIndex> window;
    const auto occludes_a_match = [&](int x, int y, DisparityIndex k) {
      for (int t = 0; t < warps.num_views(); ++t) {
        if (t == s) continue;
        const PixelIndex q = warps.Warp(int(s), t, x, y, d_min + k);
        if (!warps.Inside(q)) continue;
        const DisparityIndex held = matches[t].at(q[0], q[1]);
        if (held != kNoDisparity && held < k) return true;
      }
      return false;
    };
    for (bool changed = true; changed;) {
      changed = false;
      DisparityIndexImage next = current.Clone();
      for (int y = 0; y < warps.height(); ++y)
        for (int x = 0; x < warps.width(); ++x) {
          if (current.at(x, y) != kNoDisparity) continue;
          window.clear();
          for (int v = std::max(0, y - radius); v <= std::min(warps.height() - 1, y + radius); ++v)
            for (int u = std::max(0, x - radius); u <= std::min(warps.width() - 1, x + radius); ++u)
              if (current.at(u, v) != kNoDisparity) window.push_back(current.at(u, v));
          if (window.empty()) continue;
          std::sort(window.begin(), window.end());
          DisparityIndex chosen = window.front();
          for (int i = int(window.size() - 1) / 2; i >= 0; --i)
            if (!occludes_a_match(x, y, window[i])) {
              chosen = window[i];
              break;
            }
          next.at(x, y) = chosen;
          changed = true;
        }
      current = std::move(next);
    }
    filled[s] = std::move(current);
  });
  return filled;
}

}  // namespace

void MultiviewMatchingOptions::Check(int width, int height) const {
  cost.Check(width);
  CheckInput(!vertical_pairs || cost.max_disparity < height,
             "maximum disparity {} must be smaller than the image height {} (vertical pairs)",
             cost.max_disparity, height);
  schedule.Check();
  CheckInput(fill_radius >= 0, "fill radius {} must be >= 0", fill_radius);
}

MultiviewResult MatchMultiview(const std::vector<ImageU8>& images, const ViewWarps& warps,
                               const MultiviewMatchingOptions& options) {
  CheckInput(int(images.size()) == warps.num_views(), "{} images for {} views", images.size(),
             warps.num_views());
  for (std::size_t s = 0; s < images.size(); ++s)
    CheckInput(images[s].width() == warps.width() && images[s].height() == warps.height() &&
                   images[s].channels() == images[0].channels(),
               "view {} is {}x{} with {} channels, view 0 {}x{} with {}", s, images[s].width(),
               images[s].height(), images[s].channels(), warps.width(), warps.height(),
               images[0].channels());
  options.Check(warps.width(), warps.height());
  MultiviewRelaxation relaxation(images, warps, options);

  MultiviewResult result;
  result.num_pairs = relaxation.num_pairs();
  result.stages = RunRelaxationStages(
      options.schedule, std::int64_t(warps.width()) * warps.height() * warps.num_views(),
      "multi-view matching", [&](float lambda) { return relaxation.Iterate(lambda); },
      [&] { return relaxation.CountMatches(); });
  const int d_min = options.cost.min_disparity;
  const std::vector<DisparityIndexImage> filled =
      options.fill ? FillMedian(relaxation.matches(), warps, d_min, options.fill_radius)
                   : std::vector<DisparityIndexImage>{};
  for (int s = 0; s < warps.num_views(); ++s) {
    result.matched_px.push_back(ToDisparityPx(relaxation.matches()[s], d_min));
    result.disparity_px.push_back(options.fill ? ToDisparityPx(filled[s], d_min)
                                               : result.matched_px.back().Clone());
  }
  return result;
}

}  // namespace rayset::stereo
