#include "rayset/spiral/ldi_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rayset/core/error.h"

namespace rayset::spiral {
namespace {

// Corner k of a cell is pixel (x + kCornerX[k], y + kCornerY[k]).
constexpr int kCornerX[4] = {0, 1, 0, 1};
constexpr int kCornerY[4] = {0, 0, 1, 1};

class Triangulator {
 public:
  Triangulator(const LayeredDepthImage& ldi, double pitch_x_m, double pitch_y_m,
               const LdiSurfaceOptions& options)
      : ldi_(ldi),
        pitch_x_m_(pitch_x_m),
        pitch_y_m_(pitch_y_m),
        slope_(std::tan(options.max_inclination_deg * std::numbers::pi / 180)),
        code_m_(ldi.max_depth_m / kDepthCodes) {}

  LdiSurface Run() {
    LdiSurface surface;
    surface.cells_x = std::max(0, ldi_.width - 1);
    surface.cells_y = std::max(0, ldi_.height - 1);
    surface.offsets.reserve(std::size_t(surface.cells_x) * surface.cells_y + 1);
    surface.offsets.push_back(0);
    for (int y = 0; y < surface.cells_y; ++y) {
      for (int x = 0; x < surface.cells_x; ++x) {
        Cell(x, y, &surface.triangles);
        surface.offsets.push_back(std::uint32_t(surface.triangles.size()));
      }
    }
    return surface;
  }

 private:
  // Whether layers a and b of pixels `da` = (dx, dy) apart lie on one surface.
  bool Joined(std::uint32_t a, std::uint32_t b, int dx, int dy) const {
    const double depth_a = ldi_.Depth(int(a)), depth_b = ldi_.Depth(int(b));
    double spacing_m = std::hypot(dx * pitch_x_m_, dy * pitch_y_m_);
    // Perspective: the pixels' rays spread with depth from the centre of projection.
    if (ldi_.centre_local) spacing_m *= 1 + 0.5 * (depth_a + depth_b) / ldi_.centre_local->z();
    return std::abs(depth_a - depth_b) <= slope_ * spacing_m + code_m_;
  }

  void Cell(int x, int y, std::vector<LdiTriangle>* triangles) {
    std::array<std::uint32_t, 4> first, last;
    for (int k = 0; k < 4; ++k) {
      const std::size_t p = std::size_t(y + kCornerY[k]) * ldi_.width + x + kCornerX[k];
      first[k] = ldi_.offsets[p];
      last[k] = ldi_.offsets[p + 1];
    }
    used_.clear();
    const auto is_used = [&](std::uint32_t l) {
      return std::find(used_.begin(), used_.end(), l) != used_.end();
    };
    for (int start = 0; start < 4; ++start) {
      for (std::uint32_t l = first[start]; l < last[start]; ++l) {
        if (is_used(l)) continue;
        // The group of `l`: at every other corner, the layer nearest it in depth, if joined.
        std::array<int, 4> group = {-1, -1, -1, -1};
        group[start] = int(l);
        for (int k = 0; k < 4; ++k) {
          if (k == start) continue;
          double nearest = std::numeric_limits<double>::infinity();
          for (std::uint32_t m = first[k]; m < last[k]; ++m) {
            const double gap = std::abs(ldi_.Depth(int(m)) - ldi_.Depth(int(l)));
            if (is_used(m) || gap >= nearest ||
                !Joined(l, m, kCornerX[k] - kCornerX[start], kCornerY[k] - kCornerY[start]))
              continue;
            nearest = gap;
            group[k] = int(m);
          }
        }
        for (int k = 0; k < 4; ++k)
          if (group[k] >= 0) used_.push_back(std::uint32_t(group[k]));
        Emit(group, triangles);
      }
    }
  }

  // The triangles of a group of layers at the cell's corners (−1: none).
  void Emit(const std::array<int, 4>& group, std::vector<LdiTriangle>* triangles) const {
    const auto joined = [&](int i, int j) {
      return group[i] >= 0 && group[j] >= 0 &&
             Joined(std::uint32_t(group[i]), std::uint32_t(group[j]), kCornerX[j] - kCornerX[i],
                    kCornerY[j] - kCornerY[i]);
    };
    // The triangle without corner `omitted`: its three corners present and joined pairwise.
    std::array<bool, 4> valid;
    for (int omitted = 0; omitted < 4; ++omitted) {
      int c[3], n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != omitted) c[n++] = k;
      valid[omitted] = joined(c[0], c[1]) && joined(c[0], c[2]) && joined(c[1], c[2]);
    }
    const auto push = [&](int omitted) {
      LdiTriangle triangle;
      triangle.omitted = std::uint8_t(omitted);
      int n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != omitted) triangle.layer[n++] = std::uint32_t(group[k]);
      triangles->push_back(triangle);
    };
    // Split along the diagonal 1–2 (triangles without 3 and without 0) or 0–3.
    const bool split_12 = valid[3] && valid[0], split_03 = valid[1] && valid[2];
    if (split_12 && split_03) {
      const auto gap = [&](int i, int j) {
        return std::abs(int(ldi_.depth_code[std::size_t(group[i])]) -
                        int(ldi_.depth_code[std::size_t(group[j])]));
      };
      const bool along_12 = gap(1, 2) <= gap(0, 3);
      push(along_12 ? 3 : 1);
      push(along_12 ? 0 : 2);
    } else if (split_12 || split_03) {
      push(split_12 ? 3 : 1);
      push(split_12 ? 0 : 2);
    } else {
      for (int omitted = 0; omitted < 4; ++omitted) {
        if (!valid[omitted]) continue;
        push(omitted);
        break;
      }
    }
  }

  const LayeredDepthImage& ldi_;
  double pitch_x_m_, pitch_y_m_, slope_, code_m_;
  std::vector<std::uint32_t> used_;
};

}  // namespace

void LdiSurfaceOptions::Check() const {
  CheckInput(max_inclination_deg > 0 && max_inclination_deg < 90,
             "surface inclination {} degrees must lie in (0, 90)", max_inclination_deg);
}

LdiSurface TriangulateLayers(const LayeredDepthImage& ldi, double pitch_x_m, double pitch_y_m,
                             const LdiSurfaceOptions& options) {
  options.Check();
  ldi.Check();
  CheckInput(pitch_x_m > 0 && pitch_y_m > 0, "pixel pitch {} x {} m must be positive", pitch_x_m,
             pitch_y_m);
  return Triangulator(ldi, pitch_x_m, pitch_y_m, options).Run();
}

std::array<double, 3> TriangleWeights(const LdiTriangle& triangle, double u, double v) {
  switch (triangle.omitted) {
    case 0:  // corners 1, 2, 3; u + v >= 1
      return {1 - v, 1 - u, u + v - 1};
    case 1:  // corners 0, 2, 3; v >= u
      return {1 - v, v - u, u};
    case 2:  // corners 0, 1, 3; u >= v
      return {1 - u, u - v, v};
    default:  // corners 0, 1, 2; u + v <= 1
      return {1 - u - v, u, v};
  }
}

std::array<double, 3> TrianglePlane(const LdiTriangle& triangle,
                                    const std::array<double, 3>& values) {
  const double p = values[0], q = values[1], r = values[2];
  switch (triangle.omitted) {
    case 0:
      return {p + q - r, r - q, r - p};
    case 1:
      return {p, r - q, q - p};
    case 2:
      return {p, q - p, r - q};
    default:
      return {p, q - p, r - p};
  }
}

}  // namespace rayset::spiral
