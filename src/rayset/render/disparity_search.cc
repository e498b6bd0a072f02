#include "rayset/render/disparity_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "rayset/core/error.h"

namespace rayset::render {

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

// One pixel in the walks' 16.16 fixed point.
constexpr double kFixedOne = 65536;

// A margin inside the map on both sides, above the rounding of the fixed-point steps, keeps
// every sample inside.
constexpr double kInside = 1e-2;

// The best crossing's disparity before any is found: below every crossing's.
constexpr double kNoCrossing = -1;

struct Crossing {
  double disparity_px;  // D of the crossing point
  double x, y;          // where it lies in the view
};

// One ray's search (6.3.1): the samples of Fig. 6-9 in each reference between λ = hi and the
// stop, set up before the walks. Lane i is the ray's reference i; one array per quantity, so
// that four set-ups are computed and stored as vectors.
struct RaySearch {
  // Pixel position and σ of the segment's sample 0 (at hi) and their change per sample.
  double x0[4], y0[4], dx[4], dy[4], sigma0[4], dsigma[4];
  // The walk: samples first ... first + n lie inside the map; from there, 16.16 fixed-point
  // positions and steps and the ray's disparity in single precision.
  std::int32_t first[4], n[4], px[4], py[4], pdx[4], pdy[4];
  float fs0[4], fds[4];
  bool walkable[4];
  // The ray's range in λ, 1/κ, the stop the walks are set up for, and whether to set up four
  // references at once.
  double lo, hi, inv_kappa, set_up_for;
  bool vector;
  // The walks' crossings so far and the nearest of them.
  Crossing found[4];
  bool has[4];
  double best;
};

// Sets up lane i; false when no sample of [lo, hi] is visible inside the map.
bool SetUpWalk(const FieldRayReference& ref, double lo, double hi, int i, RaySearch* search) {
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
  search->x0[i] = x0;
  search->y0[i] = y0;
  search->dx[i] = dx;
  search->dy[i] = dy;
  search->sigma0[i] = sigma0;
  search->dsigma[i] = dsigma;
  search->first[i] = first;
  search->n[i] = last - first;
  // Positions in 16.16 fixed point from the first sample inside the map: one add and one shift
  // per axis and step (the error after n steps, n · 2^-17 px, stays inside the margin).
  search->px[i] = std::int32_t((x0 + first * dx) * kFixedOne);
  search->py[i] = std::int32_t((y0 + first * dy) * kFixedOne);
  search->pdx[i] = RoundHalfAway(dx * kFixedOne);
  search->pdy[i] = RoundHalfAway(dy * kFixedOne);
  search->fs0[i] = float(sigma0 + first * dsigma);
  search->fds[i] = float(dsigma);
  return true;
}

// Fig. 6-9 along the set-up walk of lane i: its first zero crossing of F.
bool WalkReference(const FieldRayReference& ref, const RaySearch& walk, int i, double kappa,
                   double threshold_px, Crossing* out) {
  const ImageF& map = ref.view->disparity;
  const float* data = map.row(0);
  const std::ptrdiff_t stride = map.row_stride();
  std::int32_t px = walk.px[i], py = walk.py[i];
  const std::int32_t pdx = walk.pdx[i], pdy = walk.pdy[i];
  auto sample = [&] { return data[std::ptrdiff_t(py >> 16) * stride + (px >> 16)]; };
  const float fs0 = walk.fs0[i], fds = walk.fds[i];
  auto ray_disparity = [&](int k) { return fs0 + float(k) * fds; };
  const float threshold = float(threshold_px);
  const TileMaxMap& bound = ref.view->disparity_bound;
  const int n = walk.n[i];
  // Skips are tried from samples k <= last_skip (none without a bound).
  const int last_skip = bound.empty() ? -1 : n - kSkip;
  // The ray's disparity is monotonic in k: its smallest over samples k + 1 ... k + kSkip is at
  // one end.
  const int lowest_of_skip = fds >= 0 ? 1 : kSkip;
  // Non-finite disparities (no value) need no test of their own: NaN compares false and ±inf
  // fails the threshold test, so no crossing is ever computed next to one.
  float f_previous = 1, d_previous = 0;
  for (int k = 0; k <= n; ++k, px += pdx, py += pdy) {
    const float d = sample();
    // Eq. 6-13 / 6-16: F_u(p_u) = δ_u(p_u) − (the ray's disparity at p_u).
    const float f = d - ray_disparity(k);
    if (f >= 0 && f_previous < 0 && std::abs(d - d_previous) <= threshold) {
      const double alpha = double(f_previous) / (double(f_previous) - f);
      const double at = walk.first[i] + k - 1 + alpha;
      out->disparity_px = kappa * ref.LambdaFromDisparity(walk.sigma0[i] + at * walk.dsigma[i]);
      out->x = walk.x0[i] + at * walk.dx[i];
      out->y = walk.y0[i] + at * walk.dy[i];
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

#if defined(__AVX2__)

// SetUpWalk for the four references of a ray at once: lane by lane the same operations, so the
// same samples bit for bit. Lanes whose segment needs clipping (to the view's front or to the
// map) are left to SetUpWalk.
void SetUpFourWalks(const FieldRay& ray, double lo, double hi, RaySearch* search) {
  const FieldRayReference* refs = ray.refs;
  auto lanes = [&](double FieldRayReference::*member) {
    return _mm256_setr_pd(refs[0].*member, refs[1].*member, refs[2].*member, refs[3].*member);
  };
  const __m256d ax = lanes(&FieldRayReference::ax), ay = lanes(&FieldRayReference::ay);
  const __m256d az = lanes(&FieldRayReference::az), bx = lanes(&FieldRayReference::bx);
  const __m256d by = lanes(&FieldRayReference::by), bz = lanes(&FieldRayReference::bz);
  const __m256d scale = lanes(&FieldRayReference::disparity_scale);
  const __m256d vlo = _mm256_set1_pd(lo), vhi = _mm256_set1_pd(hi), one = _mm256_set1_pd(1);
  const __m256d depth_hi = _mm256_add_pd(_mm256_mul_pd(az, vhi), bz);
  const __m256d depth_lo = _mm256_add_pd(_mm256_mul_pd(az, vlo), bz);
  const __m256d inv_hi = _mm256_div_pd(one, depth_hi), inv_lo = _mm256_div_pd(one, depth_lo);
  auto project = [](__m256d a, __m256d b, __m256d lambda, __m256d inv_depth) {
    return _mm256_mul_pd(_mm256_add_pd(_mm256_mul_pd(a, lambda), b), inv_depth);
  };
  const __m256d x0 = project(ax, bx, vhi, inv_hi), y0 = project(ay, by, vhi, inv_hi);
  const __m256d x1 = project(ax, bx, vlo, inv_lo), y1 = project(ay, by, vlo, inv_lo);
  const __m256d sigma0 = _mm256_mul_pd(_mm256_mul_pd(scale, vhi), inv_hi);
  const __m256d sigma1 = _mm256_mul_pd(_mm256_mul_pd(scale, vlo), inv_lo);
  const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
  const __m256d length = _mm256_max_pd(_mm256_and_pd(_mm256_sub_pd(x1, x0), abs_mask),
                                       _mm256_and_pd(_mm256_sub_pd(y1, y0), abs_mask));
  const __m256d steps =
      _mm256_max_pd(one, _mm256_round_pd(length, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
  const __m256d inv_steps = _mm256_div_pd(one, steps);
  const __m256d dx = _mm256_mul_pd(_mm256_sub_pd(x1, x0), inv_steps);
  const __m256d dy = _mm256_mul_pd(_mm256_sub_pd(y1, y0), inv_steps);
  const __m256d dsigma = _mm256_mul_pd(_mm256_sub_pd(sigma1, sigma0), inv_steps);
  // Every view's map has the field's image size (CameraField checks it).
  const ImageF& map = refs[0].view->disparity;
  const __m256d margin = _mm256_set1_pd(kInside);
  const __m256d width_in = _mm256_set1_pd(map.width() - kInside);
  const __m256d height_in = _mm256_set1_pd(map.height() - kInside);
  auto inside = [&](__m256d x, __m256d y) {
    return _mm256_and_pd(
        _mm256_and_pd(_mm256_cmp_pd(x, margin, _CMP_GE_OQ), _mm256_cmp_pd(x, width_in, _CMP_LT_OQ)),
        _mm256_and_pd(_mm256_cmp_pd(y, margin, _CMP_GE_OQ),
                      _mm256_cmp_pd(y, height_in, _CMP_LT_OQ)));
  };
  // Both ends in front of the view and inside the map: no clipping, first = 0, n = steps.
  const __m256d min_depth = _mm256_set1_pd(kMinDepth);
  const int plain = _mm256_movemask_pd(
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(depth_lo, min_depth, _CMP_GT_OQ),
                                  _mm256_cmp_pd(depth_hi, min_depth, _CMP_GT_OQ)),
                    _mm256_and_pd(inside(x0, y0), inside(x1, y1))));
  _mm256_storeu_pd(search->x0, x0);
  _mm256_storeu_pd(search->y0, y0);
  _mm256_storeu_pd(search->dx, dx);
  _mm256_storeu_pd(search->dy, dy);
  _mm256_storeu_pd(search->sigma0, sigma0);
  _mm256_storeu_pd(search->dsigma, dsigma);
  auto store = [](std::int32_t* to, __m128i values) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(to), values);
  };
  const __m256d fixed_one = _mm256_set1_pd(kFixedOne);
  // RoundHalfAway, lane by lane.
  auto round_half_away = [&](__m256d v) {
    const __m256d whole = _mm256_round_pd(v, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
    const __m256d fraction = _mm256_sub_pd(v, whole);
    const __m256d up = _mm256_and_pd(_mm256_cmp_pd(fraction, _mm256_set1_pd(0.5), _CMP_GE_OQ), one);
    const __m256d down =
        _mm256_and_pd(_mm256_cmp_pd(fraction, _mm256_set1_pd(-0.5), _CMP_LE_OQ), one);
    return _mm256_cvttpd_epi32(_mm256_sub_pd(_mm256_add_pd(whole, up), down));
  };
  store(search->first, _mm_setzero_si128());
  store(search->n, _mm256_cvttpd_epi32(steps));
  store(search->px, _mm256_cvttpd_epi32(_mm256_mul_pd(x0, fixed_one)));
  store(search->py, _mm256_cvttpd_epi32(_mm256_mul_pd(y0, fixed_one)));
  store(search->pdx, round_half_away(_mm256_mul_pd(dx, fixed_one)));
  store(search->pdy, round_half_away(_mm256_mul_pd(dy, fixed_one)));
  _mm_storeu_ps(search->fs0, _mm256_cvtpd_ps(sigma0));
  _mm_storeu_ps(search->fds, _mm256_cvtpd_ps(dsigma));
  for (int i = 0; i < 4; ++i)
    search->walkable[i] = (plain >> i & 1) || SetUpWalk(refs[i], lo, hi, i, search);
}

#endif

// Sets up references [from, count) for the part of the range in front of `stop`: four at once
// in vectors where the CPU has AVX2 and the search asks for it (lanes before `from` are then
// set up too; their walks are done).
void SetUpWalks(const FieldRay& ray, double stop, int from, RaySearch* search) {
  if (!(stop < search->hi)) {
    std::fill(search->walkable + from, search->walkable + 4, false);
    return;
  }
#if defined(__AVX2__)
  if (search->vector && ray.count == 4) return SetUpFourWalks(ray, stop, search->hi, search);
#endif
  for (int i = from; i < ray.count; ++i)
    search->walkable[i] = SetUpWalk(ray.refs[i], stop, search->hi, i, search);
}

// Every reference set up for the whole range: the first one's walk needs no more, and the
// others' set-ups stand as long as no crossing moves their stop.
void StartSearch(const FieldRay& ray, const DisparityRange& range, bool vector, RaySearch* search) {
  search->vector = vector;
  search->inv_kappa = 1 / ray.kappa;
  search->lo = range.min_px * search->inv_kappa;
  search->hi = std::min(range.max_px * search->inv_kappa, ray.lambda_max);
  search->set_up_for = search->lo;
  search->best = kNoCrossing;
  std::fill(search->has, search->has + 4, false);
  SetUpWalks(ray, search->lo, 0, search);
}

// Reference i's walk, after those before it: each reference is searched only in front of the
// coincidence band of the best crossing so far, and the references not yet walked are set up
// again, together, when a crossing moves it.
void SearchReference(const FieldRay& ray, const DisparitySearchOptions& options,
                     double threshold_px, int i, RaySearch* search) {
  const double stop =
      std::max(search->lo, (search->best - options.coincidence_px) * search->inv_kappa);
  if (stop != search->set_up_for) {
    search->set_up_for = stop;
    SetUpWalks(ray, stop, i, search);
  }
  search->has[i] = search->walkable[i] && WalkReference(ray.refs[i], *search, i, ray.kappa,
                                                        threshold_px, &search->found[i]);
  if (search->has[i]) search->best = std::max(search->best, search->found[i].disparity_px);
}

// After every reference's walk: the colour as DisparitySearchRay writes it.
bool Blend(const FieldRay& ray, const DisparitySearchOptions& options, const RaySearch& search,
           float* rgb) {
  if (search.best < 0) return false;
  float sum[3] = {0, 0, 0};
  double total = 0;
  for (int i = 0; i < ray.count; ++i) {
    if (!search.has[i] || search.found[i].disparity_px < search.best - options.coincidence_px)
      continue;
    float color[3];
    ray.refs[i].view->color.SampleBilinear(search.found[i].x, search.found[i].y, color);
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
  StartSearch(ray, range, false, &search);
  const double threshold_px = options.threshold * range.max_px;
  for (int i = 0; i < ray.count; ++i) SearchReference(ray, options, threshold_px, i, &search);
  return Blend(ray, options, search, rgb);
}

void DisparitySearchRow(const FieldRay* rays, int count, const DisparityRange& range,
                        const DisparitySearchOptions& options, float* rgb, std::uint8_t* found) {
  auto next_in_field = [&](int x) {
    for (; x < count && !rays[x].in_field; ++x) found[x] = 0;
    return x;
  };
  const double threshold_px = options.threshold * range.max_px;
  // Two rays in lockstep, reference by reference: each ray's walks and set-ups wait on each
  // other (a walk's crossing sets the next set-up's stop, a set-up starts the next walk), the
  // other ray's fill the wait.
  RaySearch searches[2];
  for (int a = next_in_field(0); a < count;) {
    const int b = next_in_field(a + 1);
    const bool pair = b < count;
    StartSearch(rays[a], range, true, &searches[0]);
    if (pair) StartSearch(rays[b], range, true, &searches[1]);
    for (int i = 0; i < 4; ++i) {
      if (i < rays[a].count) SearchReference(rays[a], options, threshold_px, i, &searches[0]);
      if (pair && i < rays[b].count)
        SearchReference(rays[b], options, threshold_px, i, &searches[1]);
    }
    found[a] = Blend(rays[a], options, searches[0], rgb + 3 * a);
    if (!pair) break;
    found[b] = Blend(rays[b], options, searches[1], rgb + 3 * b);
    a = next_in_field(b + 1);
  }
}

}  // namespace rayset::render
