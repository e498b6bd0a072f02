#include "rayset/morph/region_scanline.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "rayset/core/parallel.h"

namespace rayset::morph {
namespace {

struct Edge {
  double x0, y0, dx_dy;  // x at y0 and its change per unit of y
  int row_end;           // first row whose centre lies past the edge
  int region;
};

struct Crossing {
  double x;
  int region;
};

}  // namespace

ImageI32 AssignRegionsByScanline(const std::vector<PolygonWithHoles>& shapes,
                                 const std::vector<int>& priorities, int width, int height) {
  CheckInput(shapes.size() == priorities.size(), "{} shapes but {} priorities", shapes.size(),
             priorities.size());
  ImageI32 labels(width, height, 1, -1);
  // Rank of each region in the visibility order: higher priority first, then lower index.
  std::vector<int> order(shapes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int u, int v) { return priorities[u] > priorities[v]; });
  std::vector<int> rank(shapes.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = int(r);

  // Edge table: each non-horizontal edge is filed under the first row whose centre
  // y + 0.5 satisfies ymin <= y + 0.5 < ymax (the half-open rule of PolygonContains).
  std::vector<std::vector<Edge>> edge_table(std::max(height, 0));
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    for (const Segment2& e : shapes[s].BoundarySegments()) {
      Point2 lo = e.p, hi = e.q;
      if (lo.y() > hi.y()) std::swap(lo, hi);
      if (lo.y() == hi.y()) continue;
      const int row_begin = std::max(0, int(std::ceil(lo.y() - 0.5)));
      const int row_end = std::min(height, int(std::ceil(hi.y() - 0.5)));
      if (row_begin >= row_end) continue;
      edge_table[row_begin].push_back(
          {lo.x(), lo.y(), (hi.x() - lo.x()) / (hi.y() - lo.y()), row_end, int(s)});
    }
  }

  // The active edge list is carried from row to row; rows are then filled independently.
  std::vector<std::vector<Crossing>> crossings(std::max(height, 0));
  std::vector<Edge> active;
  for (int y = 0; y < height; ++y) {
    std::erase_if(active, [y](const Edge& e) { return e.row_end <= y; });
    active.insert(active.end(), edge_table[y].begin(), edge_table[y].end());
    const double yc = y + 0.5;
    for (const Edge& e : active) crossings[y].push_back({e.x0 + (yc - e.y0) * e.dx_dy, e.region});
  }

  ParallelFor(0, height, [&](std::int64_t y) {
    std::vector<Crossing>& row_crossings = crossings[y];
    std::sort(row_crossings.begin(), row_crossings.end(),
              [](const Crossing& u, const Crossing& v) { return u.x < v.x; });
    // Regions whose interior the sweep is in, keyed by rank: the visible one is the first.
    std::set<int> inside;
    std::int32_t* row = labels.row(int(y));
    for (std::size_t k = 0; k < row_crossings.size(); ++k) {
      const int r = rank[row_crossings[k].region];
      if (!inside.erase(r)) inside.insert(r);
      if (inside.empty() || k + 1 == row_crossings.size()) continue;
      // Pixels whose centre i + 0.5 lies in [x_k, x_{k+1}).
      const int first = std::max(0, int(std::ceil(row_crossings[k].x - 0.5)));
      const int last = std::min(width, int(std::ceil(row_crossings[k + 1].x - 0.5)));
      const std::int32_t label = order[*inside.begin()];
      for (int i = first; i < last; ++i) row[i] = label;
    }
  });
  return labels;
}

}  // namespace rayset::morph
