#pragma once

#include <cmath>
#include <numbers>
#include <random>

#include "rayset/morph/morph_regions.h"

namespace rayset::morph::testing {

// A star-shaped polygon around `centre` (never self-intersecting): `vertices` corners at even
// angles, radii drawn from [r_min, r_max]. For the region tests.
inline Polygon2 RandomStar(std::mt19937& rng, const Point2& centre, double r_min, double r_max,
                           int vertices) {
  std::uniform_real_distribution<double> radius(r_min, r_max);
  Polygon2 polygon;
  for (int k = 0; k < vertices; ++k) {
    const double angle = 2 * std::numbers::pi * k / vertices;
    polygon.push_back(centre + radius(rng) * Point2(std::cos(angle), std::sin(angle)));
  }
  return polygon;
}

}  // namespace rayset::morph::testing
