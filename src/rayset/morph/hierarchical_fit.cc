#include "rayset/morph/hierarchical_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "rayset/core/parallel.h"

namespace rayset::morph {
namespace {

// Burt's 5-tap generating kernel, [1 4 6 4 1] / 16.
constexpr std::array<double, 5> kKernel = {1 / 16.0, 4 / 16.0, 6 / 16.0, 4 / 16.0, 1 / 16.0};

// Moment images of one pyramid level. Level-l pixel (i, j) sits at level-0 pixel (2^l i, 2^l j);
// moments are about that centre, in level-0 pixels.
struct MomentLevel {
  int width = 0, height = 0, channels = 0;
  // Per pixel: m0, mx, my, mxx, mxy, myy (support-weighted sums of 1, x, y, x², xy, y²).
  std::vector<double> geometry;
  // Per pixel and channel: d0, dx, dy (support-weighted sums of I, x I, y I).
  std::vector<double> data;

  double* g(int x, int y) { return &geometry[(std::size_t(y) * width + x) * 6]; }
  const double* g(int x, int y) const { return &geometry[(std::size_t(y) * width + x) * 6]; }
  double* d(int x, int y) { return &data[(std::size_t(y) * width + x) * 3 * channels]; }
  const double* d(int x, int y) const { return &data[(std::size_t(y) * width + x) * 3 * channels]; }
};

MomentLevel Reduce(const MomentLevel& fine, double step) {
  MomentLevel coarse;
  coarse.width = (fine.width + 1) / 2;
  coarse.height = (fine.height + 1) / 2;
  coarse.channels = fine.channels;
  const int nc = fine.channels;
  coarse.geometry.assign(std::size_t(coarse.width) * coarse.height * 6, 0.0);
  coarse.data.assign(std::size_t(coarse.width) * coarse.height * 3 * nc, 0.0);
  ParallelFor(0, coarse.height, [&](std::int64_t cy) {
    for (int cx = 0; cx < coarse.width; ++cx) {
      double* G = coarse.g(cx, int(cy));
      double* D = coarse.d(cx, int(cy));
      for (int ky = -2; ky <= 2; ++ky) {
        const int fy = 2 * int(cy) + ky;
        if (fy < 0 || fy >= fine.height) continue;
        for (int kx = -2; kx <= 2; ++kx) {
          const int fx = 2 * cx + kx;
          if (fx < 0 || fx >= fine.width) continue;
          const double w = kKernel[kx + 2] * kKernel[ky + 2];
          const double ox = kx * step, oy = ky * step;  // fine centre − coarse centre
          const double* g = fine.g(fx, fy);
          // Moments about the coarse centre from moments about the fine one (binomial shift).
          G[0] += w * g[0];
          G[1] += w * (g[1] + ox * g[0]);
          G[2] += w * (g[2] + oy * g[0]);
          G[3] += w * (g[3] + 2 * ox * g[1] + ox * ox * g[0]);
          G[4] += w * (g[4] + ox * g[2] + oy * g[1] + ox * oy * g[0]);
          G[5] += w * (g[5] + 2 * oy * g[2] + oy * oy * g[0]);
          const double* d = fine.d(fx, fy);
          for (int c = 0; c < nc; ++c) {
            D[3 * c] += w * d[3 * c];
            D[3 * c + 1] += w * (d[3 * c + 1] + ox * d[3 * c]);
            D[3 * c + 2] += w * (d[3 * c + 2] + oy * d[3 * c]);
          }
        }
      }
    }
  });
  return coarse;
}

// Per pixel and channel the polynomial (value at the centre, slope in x, slope in y) and, per
// pixel, the confidence of the fit.
struct Fit {
  std::vector<double> coefficients;  // 3 per channel per pixel
  std::vector<double> confidence;    // 1 per pixel
};

Fit FitLevel(const MomentLevel& level, double variance, const HierarchicalFitOptions& options) {
  const int nc = level.channels;
  Fit fit;
  fit.coefficients.assign(std::size_t(level.width) * level.height * 3 * nc, 0.0);
  fit.confidence.assign(std::size_t(level.width) * level.height, 0.0);
  ParallelFor(0, level.height, [&](std::int64_t y) {
    for (int x = 0; x < level.width; ++x) {
      const std::size_t index = std::size_t(y) * level.width + x;
      const double* g = level.g(x, int(y));
      const double* d = level.d(x, int(y));
      double* c = &fit.coefficients[index * 3 * nc];
      fit.confidence[index] = std::clamp(g[0], 0.0, 1.0);
      if (g[0] < 1e-12) continue;
      if (options.degree == 1 && variance > 0) {
        // Normal equations of min Σ S (I − c0 − c1 x − c2 y)² under the window.
        const double ridge = options.slope_ridge * g[0] * variance;
        Eigen::Matrix3d m;
        m << g[0], g[1], g[2], g[1], g[3] + ridge, g[4], g[2], g[4], g[5] + ridge;
        const Eigen::LDLT<Eigen::Matrix3d> solver(m);
        if (solver.info() == Eigen::Success) {
          for (int k = 0; k < nc; ++k) {
            const Eigen::Vector3d s =
                solver.solve(Eigen::Vector3d(d[3 * k], d[3 * k + 1], d[3 * k + 2]));
            c[3 * k] = s[0];
            c[3 * k + 1] = s[1];
            c[3 * k + 2] = s[2];
          }
          continue;
        }
      }
      for (int k = 0; k < nc; ++k) c[3 * k] = d[3 * k] / g[0];
    }
  });
  return fit;
}

// The coarse polynomials carried to the pixels of the next finer level: linear interpolation
// between the (one or two per axis) nearest coarse pixels, each polynomial evaluated at the fine
// pixel's centre. `step` is the fine level's pixel size in level-0 pixels.
std::vector<double> Expand(const std::vector<double>& coarse, int coarse_width, int coarse_height,
                           int width, int height, int nc, double step) {
  std::vector<double> fine(std::size_t(width) * height * 3 * nc, 0.0);
  auto neighbours = [](int i, int coarse_size, std::array<int, 2>& idx, std::array<double, 2>& w) {
    idx = {i / 2, i / 2};
    w = {1.0, 0.0};
    if (i % 2 == 1 && i / 2 + 1 < coarse_size) {
      idx[1] = i / 2 + 1;
      w = {0.5, 0.5};
    }
  };
  ParallelFor(0, height, [&](std::int64_t y) {
    std::array<int, 2> iy, ix;
    std::array<double, 2> wy, wx;
    neighbours(int(y), coarse_height, iy, wy);
    for (int x = 0; x < width; ++x) {
      neighbours(x, coarse_width, ix, wx);
      double* f = &fine[(std::size_t(y) * width + x) * 3 * nc];
      for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
          const double w = wy[a] * wx[b];
          if (w == 0) continue;
          const double oy = (int(y) - 2 * iy[a]) * step, ox = (x - 2 * ix[b]) * step;
          const double* c = &coarse[(std::size_t(iy[a]) * coarse_width + ix[b]) * 3 * nc];
          for (int k = 0; k < nc; ++k) {
            f[3 * k] += w * (c[3 * k] + ox * c[3 * k + 1] + oy * c[3 * k + 2]);
            f[3 * k + 1] += w * c[3 * k + 1];
            f[3 * k + 2] += w * c[3 * k + 2];
          }
        }
      }
    }
  });
  return fine;
}

}  // namespace

void HierarchicalFitOptions::Check() const {
  CheckInput(degree == 0 || degree == 1, "polynomial fit degree {} must be 0 or 1", degree);
  CheckInput(slope_ridge >= 0 && std::isfinite(slope_ridge), "slope ridge {} must be >= 0",
             slope_ridge);
}

ImageF HierarchicalPolynomialFit(const ImageF& image, const ImageF& support,
                                 const HierarchicalFitOptions& options) {
  options.Check();
  CheckInput(support.channels() == 1 && support.width() == image.width() &&
                 support.height() == image.height(),
             "support image is {}x{}x{}, expected {}x{}x1", support.width(), support.height(),
             support.channels(), image.width(), image.height());
  const int width = image.width(), height = image.height(), nc = image.channels();
  ImageF result(width, height, nc, 0.f);
  if (image.empty()) return result;

  // Level 0: each pixel's own sample, weighted by its support.
  std::vector<MomentLevel> pyramid(1);
  pyramid[0].width = width;
  pyramid[0].height = height;
  pyramid[0].channels = nc;
  pyramid[0].geometry.assign(std::size_t(width) * height * 6, 0.0);
  pyramid[0].data.assign(std::size_t(width) * height * 3 * nc, 0.0);
  std::vector<float> lo(nc, std::numeric_limits<float>::infinity()), hi(nc, -lo[0]);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double s = std::clamp(double(support.at(x, y)), 0.0, 1.0);
      pyramid[0].g(x, y)[0] = s;
      for (int c = 0; c < nc; ++c) {
        pyramid[0].d(x, y)[3 * c] = s * image.at(x, y, c);
        if (s > 0) {
          lo[c] = std::min(lo[c], image.at(x, y, c));
          hi[c] = std::max(hi[c], image.at(x, y, c));
        }
      }
    }
  }
  if (!(lo[0] <= hi[0])) return result;  // nothing known
  while (pyramid.back().width > 1 || pyramid.back().height > 1)
    pyramid.push_back(Reduce(pyramid.back(), std::ldexp(1.0, int(pyramid.size()) - 1)));

  // From the coarsest level down: F_l = c_l fit_l + (1 − c_l) EXPAND(F_{l+1}).
  const int top = int(pyramid.size()) - 1;
  // Variance of the level-l window in level-0 pixels²: Σ_{k<l} 4^k (the kernel's is 1).
  auto variance = [](int l) { return (std::ldexp(1.0, 2 * l) - 1) / 3; };
  std::vector<double> combined = FitLevel(pyramid[top], variance(top), options).coefficients;
  for (int l = top - 1; l >= 0; --l) {
    const MomentLevel& level = pyramid[l];
    std::vector<double> expanded = Expand(combined, pyramid[l + 1].width, pyramid[l + 1].height,
                                          level.width, level.height, nc, std::ldexp(1.0, l));
    const Fit fit = FitLevel(level, variance(l), options);
    for (std::size_t i = 0; i < fit.confidence.size(); ++i) {
      const double conf = fit.confidence[i];
      for (int k = 0; k < 3 * nc; ++k) {
        double& e = expanded[i * 3 * nc + k];
        e = conf * fit.coefficients[i * 3 * nc + k] + (1 - conf) * e;
      }
    }
    combined = std::move(expanded);
  }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < nc; ++c)
        result.at(x, y, c) = std::clamp(
            float(combined[(std::size_t(y) * width + x) * 3 * nc + 3 * c]), lo[c], hi[c]);
  return result;
}

}  // namespace rayset::morph
