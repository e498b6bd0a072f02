#include "rayset/render/disparity_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "rayset/core/error.h"

namespace rayset {

void DisparitySearchOptions::Check() const {
  CheckInput(std::isfinite(threshold) && threshold > 0,
             "rubber-sheet threshold {} must be positive", threshold);
  CheckInput(std::isfinite(coincidence_px) && coincidence_px >= 0,
             "coincidence tolerance {} px must be non-negative", coincidence_px);
}

namespace {

// The smallest depth (in the view, relative to |d̂|) a sample may have: the image plane of
// 6.2.2 lies in front of every scene point.
constexpr double kMinDepth = 1e-6;

// Clips [lo, hi] to the λ where the view sees X(λ) in front of it; false when empty.
bool ClipVisible(const FieldRayReference& ref, double* lo, double* hi) {
  if (ref.Depth(*lo) <= kMinDepth) {
    if (ref.az <= 0) return false;
    *lo = (kMinDepth - ref.bz) / ref.az;
  }
  if (ref.Depth(*hi) <= kMinDepth) {
    if (ref.az >= 0) return false;
    *hi = (kMinDepth - ref.bz) / ref.az;
  }
  return *lo < *hi;
}

// std::lround without its library call (a tenth of the search's instructions): half away from
// zero, exactly, for |v| < 2^31.
std::int32_t RoundHalfAway(double v) {
  const double whole = std::trunc(v);
  const double fraction = v - whole;  // exact
  return std::int32_t(whole) + (fraction >= 0.5) - (fraction <= -0.5);
}

// Steps of at most one pixel per axis: the pixels of the kSkip samples after sample k are at
// most kSkip + 1 (rounding) = kTileSize pixels from its pixel, where the tile bound holds.
constexpr int kSkip = TileMaxMap::kTileSize - 1;

struct Crossing {
  double disparity_px;  // D of the crossing point
  double x, y;          // where it lies in the view
};

// The samples of Fig. 6-9 in one reference between λ = hi and λ = lo: everything the walk needs,
// set up before it.
struct Walk {
  const FieldRayReference* ref;
  double x0, y0, dx, dy, sigma0, dsigma;
  int first, n;
  std::int32_t px, py, pdx, pdy;
  float fs0, fds;
  int last_skip, lowest_of_skip;
};

// False when no sample of [lo, hi] is visible inside the map.
bool SetUpWalk(const FieldRayReference& ref, double lo, double hi, Walk* walk) {
  if (!ClipVisible(ref, &lo, &hi)) return false;
  // Divisions are the costly part of the set-up: one reciprocal per endpoint and per axis.
  const double inv_hi = 1 / ref.Depth(hi), inv_lo = 1 / ref.Depth(lo);
  const double x0 = (ref.ax * hi + ref.bx) * inv_hi, y0 = (ref.ay * hi + ref.by) * inv_hi;
  const double x1 = (ref.ax * lo + ref.bx) * inv_lo, y1 = (ref.ay * lo + ref.by) * inv_lo;
  const double sigma0 = ref.disparity_scale * hi * inv_hi;
  const double sigma1 = ref.disparity_scale * lo * inv_lo;
  // Pixel positions and the view's inverse depth are both linear along the epipolar segment
  // b_u m_u, so one-pixel steps are uniform in both.
  const int steps = std::max(1, int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
  const double inv_steps = 1.0 / steps;
  const double dx = (x1 - x0) * inv_steps, dy = (y1 - y0) * inv_steps,
               dsigma = (sigma1 - sigma0) * inv_steps;
  const ImageF& map = ref.view->disparity;
  // A margin on both sides, above the rounding of the fixed-point steps below, keeps every
  // sample inside.
  constexpr double kInside = 1e-2;
  const double width_in = map.width() - kInside, height_in = map.height() - kInside;
  auto inside = [&](double x, double y) {
    return x >= kInside && x < width_in && y >= kInside && y < height_in;
  };
  // The steps whose sample lies inside the map: kInside <= x0 + k dx < width_in, likewise for y.
  double k_first = 0, k_last = steps;
  auto clip = [&](double start, double step, double size_in) {
    if (step == 0) {
      if (start < kInside || start >= size_in) k_first = steps + 1.0;
      return;
    }
    const double inv_step = 1 / step;
    const double a = (kInside - start) * inv_step, b = (size_in - start) * inv_step;
    k_first = std::max(k_first, std::min(a, b));
    k_last = std::min(k_last, std::max(a, b));
  };
  // The map is convex: a segment with both ends inside (most are) needs no clipping.
  if (!inside(x0, y0) || !inside(x1, y1)) {
    clip(x0, dx, width_in);
    clip(y0, dy, height_in);
  }
  const int first = int(std::ceil(k_first)), last = int(std::floor(k_last));
  walk->ref = &ref;
  walk->x0 = x0;
  walk->y0 = y0;
  walk->dx = dx;
  walk->dy = dy;
  walk->sigma0 = sigma0;
  walk->dsigma = dsigma;
  walk->first = first;
  walk->n = last - first;
  // Positions in 16.16 fixed point from the first sample inside the map: one add and one shift
  // per axis and step (the error after n steps, n · 2^-17 px, stays inside the margin).
  constexpr double kOne = 65536;
  walk->px = std::int32_t((x0 + first * dx) * kOne);
  walk->py = std::int32_t((y0 + first * dy) * kOne);
  walk->pdx = RoundHalfAway(dx * kOne);
  walk->pdy = RoundHalfAway(dy * kOne);
  walk->fs0 = float(sigma0 + first * dsigma);
  walk->fds = float(dsigma);
  // Skips are tried from samples k <= last_skip (none without a bound).
  walk->last_skip = ref.view->disparity_bound.empty() ? -1 : walk->n - kSkip;
  // The ray's disparity is monotonic in k: its smallest over samples k + 1 ... k + kSkip is at
  // one end.
  walk->lowest_of_skip = walk->fds >= 0 ? 1 : kSkip;
  return true;
}

// Fig. 6-9 along a set-up walk: its first zero crossing of F.
bool WalkReference(const Walk& walk, double kappa, double threshold_px, Crossing* out) {
  const FieldRayReference& ref = *walk.ref;
  const ImageF& map = ref.view->disparity;
  const float* data = map.row(0);
  const std::ptrdiff_t stride = map.row_stride();
  std::int32_t px = walk.px, py = walk.py;
  const std::int32_t pdx = walk.pdx, pdy = walk.pdy;
  auto sample = [&] { return data[std::ptrdiff_t(py >> 16) * stride + (px >> 16)]; };
  const float fs0 = walk.fs0, fds = walk.fds;
  auto ray_disparity = [&](int k) { return fs0 + float(k) * fds; };
  const float threshold = float(threshold_px);
  const TileMaxMap& bound = ref.view->disparity_bound;
  const int n = walk.n, last_skip = walk.last_skip, lowest_of_skip = walk.lowest_of_skip;
  // Non-finite disparities (no value) need no test of their own: NaN compares false and ±inf
  // fails the threshold test, so no crossing is ever computed next to one.
  float f_previous = 1, d_previous = 0;
  for (int k = 0; k <= n; ++k, px += pdx, py += pdy) {
    const float d = sample();
    // Eq. 6-13 / 6-16: F_u(p_u) = δ_u(p_u) − (the ray's disparity at p_u).
    const float f = d - ray_disparity(k);
    if (f >= 0 && f_previous < 0 && std::abs(d - d_previous) <= threshold) {
      const double alpha = double(f_previous) / (double(f_previous) - f);
      const double at = walk.first + k - 1 + alpha;
      const double s = (walk.sigma0 + at * walk.dsigma) / ref.disparity_scale;
      out->disparity_px = kappa * ref.LambdaFromInverseDepth(s);
      out->x = walk.x0 + at * walk.dx;
      out->y = walk.y0 + at * walk.dy;
      return true;
    }
    f_previous = f;
    d_previous = d;
    // While the map near sample k lies below the ray over the next kSkip samples, F < 0 at all
    // of them and none can be a crossing: go on from the last of them.
    while (k <= last_skip && bound.Near(px >> 16, py >> 16) < ray_disparity(k + lowest_of_skip)) {
      k += kSkip;
      px += kSkip * pdx;
      py += kSkip * pdy;
      d_previous = sample();
      f_previous = d_previous - ray_disparity(k);
    }
  }
  return false;
}

// The best crossing's disparity before any is found: below every crossing's.
constexpr double kNoCrossing = -1;

// One ray's search (6.3.1): the set-ups of its references' walks and the range they span.
struct RaySearch {
  double lo, hi, inv_kappa;
  Walk walks[4];
  bool walkable[4];
};

// Sets up the walks of references [from, to) for the best crossing so far.
void SetUpWalks(const FieldRay& ray, const DisparitySearchOptions& options, double best, int from,
                int to, RaySearch* search) {
  // Only crossings in front of the coincidence band of the best so far can matter.
  const double stop = std::max(search->lo, (best - options.coincidence_px) * search->inv_kappa);
  for (int j = from; j < to; ++j)
    search->walkable[j] =
        stop < search->hi && SetUpWalk(ray.refs[j], stop, search->hi, &search->walks[j]);
}

// The set-up of the first reference, which no crossing found so far limits.
void StartSearch(const FieldRay& ray, const DisparityRange& range,
                 const DisparitySearchOptions& options, RaySearch* search) {
  search->inv_kappa = 1 / ray.kappa;
  search->lo = range.min_px * search->inv_kappa;
  search->hi = std::min(range.max_px * search->inv_kappa, ray.lambda_max);
  SetUpWalks(ray, options, kNoCrossing, 0, std::min(ray.count, 1), search);
}

// The walks, in order, after StartSearch; the colour as DisparitySearchRay writes it.
bool FinishSearch(const FieldRay& ray, const DisparityRange& range,
                  const DisparitySearchOptions& options, RaySearch* search, float* rgb) {
  const double threshold_px = options.threshold * range.max_px;
  Crossing found[4];
  bool has[4] = {false, false, false, false};
  double best = kNoCrossing;
  // Each reference is searched only in front of the best crossing so far. The first was set up
  // alone (its crossing usually sets the others' stop); the rest are set up together, so that
  // their divisions overlap instead of each waiting for the walk before it, and again only when
  // a crossing moves the best one.
  int set_up = std::min(ray.count, 1);  // walks i < set_up hold the set-up for best == set_for
  double set_for = best;
  for (int i = 0; i < ray.count; ++i) {
    if (i == set_up || best != set_for) {
      set_up = ray.count;
      set_for = best;
      SetUpWalks(ray, options, best, i, set_up, search);
    }
    if (!search->walkable[i]) continue;
    has[i] = WalkReference(search->walks[i], ray.kappa, threshold_px, &found[i]);
    if (has[i]) best = std::max(best, found[i].disparity_px);
  }
  if (best < 0) return false;
  float sum[3] = {0, 0, 0};
  double total = 0;
  for (int i = 0; i < ray.count; ++i) {
    if (!has[i] || found[i].disparity_px < best - options.coincidence_px) continue;
    float color[3];
    ray.refs[i].view->color.SampleBilinear(found[i].x, found[i].y, color);
    const double weight = ray.refs[i].weight + 1e-6;
    for (int c = 0; c < 3; ++c) sum[c] += float(weight * color[c]);
    total += weight;
  }
  for (int c = 0; c < 3; ++c) rgb[c] = float(sum[c] / total);
  return true;
}

}  // namespace

bool DisparitySearchRay(const FieldRay& ray, const DisparityRange& range,
                        const DisparitySearchOptions& options, float* rgb) {
  RaySearch search;
  StartSearch(ray, range, options, &search);
  return FinishSearch(ray, range, options, &search, rgb);
}

void DisparitySearchRow(const FieldRay* rays, int count, const DisparityRange& range,
                        const DisparitySearchOptions& options, float* rgb, std::uint8_t* found) {
  auto next_in_field = [&](int x) {
    for (; x < count && !rays[x].in_field; ++x) found[x] = 0;
    return x;
  };
  // Two searches in flight: the next ray's first set-up comes before this ray's walks, whose
  // exits (branches on loaded data) would otherwise hold it back.
  RaySearch searches[2];
  int x = next_in_field(0);
  if (x < count) StartSearch(rays[x], range, options, &searches[0]);
  for (int slot = 0; x < count; slot ^= 1) {
    const int next = next_in_field(x + 1);
    if (next < count) StartSearch(rays[next], range, options, &searches[slot ^ 1]);
    found[x] = FinishSearch(rays[x], range, options, &searches[slot], rgb + 3 * x);
    x = next;
  }
}

}  // namespace rayset
