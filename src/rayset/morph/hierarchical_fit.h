#pragma once

#include "rayset/core/image.h"

namespace rayset::morph {

// Burt's hierarchical polynomial fit filter [19] ("moment images"): recovers the unknown part of
// an image from its known part. A Gaussian pyramid of weighted moment images (support sums,
// first and second moments of position, and the support-weighted data with its first moments,
// all about each pixel's own centre) gives at every level and pixel a least-squares polynomial
// fit to the known data under a window that doubles per level. From the coarsest level down,
// each level keeps its own fit in proportion to its confidence (its share of known samples) and
// takes the rest from the level above; the finest level keeps the known colours with weight S.
struct HierarchicalFitOptions {
  // Degree of the local polynomial fits: 0 (weighted mean, "push–pull") or 1 (plane, Burt's
  // first-order fit, which continues gradients into the hole).
  int degree = 1;
  // Ridge on the slopes of a degree-1 fit, as a fraction of the window's variance: keeps fits to
  // nearly collinear samples from tilting wildly.
  double slope_ridge = 0.01;

  // Throws InputError unless degree is 0 or 1 and slope_ridge >= 0.
  void Check() const;
};

// `image` has any number of channels; `support` has one channel in [0, 1] and the same size
// (the support image S of 4.3.2: 1 known, 0 unknown, values between down-weight the known
// colour). Returns S · image + (1 − S) · fit, clamped per channel to the range of the known
// values. Where no pixel at all is known, the result is 0.
ImageF HierarchicalPolynomialFit(const ImageF& image, const ImageF& support,
                                 const HierarchicalFitOptions& options = {});

}  // namespace rayset::morph
