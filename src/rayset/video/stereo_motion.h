#pragma once

#include <vector>

#include "rayset/core/image.h"

namespace rayset::video {

// Stereo-motion analysis (thesis 7.2.1): the disparities of one view at one time step checked
// against those of the same view at the neighbouring steps. The view's pixels are followed to
// each neighbouring step by optical flow (OpenCV's DIS, kept only where the flow back returns
// to the pixel), and a disparity is compared with the one found there:
//  * a disparity of the step's own matching that every neighbour it can be compared with
//    contradicts is removed (one of the two matches is wrong, and a static or slowly moving
//    point keeps its disparity);
//  * one that a neighbour confirms is kept;
//  * where the step's matching left a pixel unassigned, the value its relaxation filled in there
//    (the candidate) is added when a neighbour's own match confirms it and none contradicts it.
struct StereoMotionOptions {
  // Two disparities agree within this many pixels.
  double agreement_px = 1.0;
  // The flow to a neighbour and back must return within this many pixels.
  double flow_round_trip_px = 0.5;
  // Throws InputError unless both are positive and finite.
  void Check() const;
};

// One view at a neighbouring time step: its picture and its own matches (+inf unassigned).
struct TemporalNeighbour {
  const ImageU8* image = nullptr;
  const ImageF* matched_px = nullptr;
};

struct StereoMotionResult {
  // The view's disparities after the check, +inf where unassigned.
  ImageF disparity_px;
  int kept = 0;
  int confirmed = 0;
  int removed = 0;
  int added = 0;
};

// `image` the view's picture at this step (8-bit RGB), `matched_px` its matches (+inf where
// unassigned), `candidates_px` the filled-in values (+inf where none), all one size; the
// neighbours' pictures and matches of that size too. With no neighbours the matches come back
// unchanged. Throws InputError for mismatched sizes.
StereoMotionResult CheckWithMotion(const ImageU8& image, const ImageF& matched_px,
                                   const ImageF& candidates_px,
                                   const std::vector<TemporalNeighbour>& neighbours,
                                   const StereoMotionOptions& options = {});

}  // namespace rayset::video
