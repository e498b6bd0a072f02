#pragma once

#include <string>

#include "rayset/capture/field_steps.h"
#include "rayset/render/field_disparities.h"
#include "rayset/video/stereo_motion.h"

namespace rayset::video {

// The disparity maps of a rig's field over time (thesis 6.5.4, with the stereo-motion check of
// 7.2.1). Each time step's field (OUT/field/NNNN/transforms.json, written by `rayset video
// field`) is matched on its own by the reliability-based multi-view matching (chapter 5):
//   NNNN/matching/cC_rR.pfm             its confirmed matches (+inf unassigned),
//   NNNN/matching/cC_rR_candidates.pfm  the values its relaxation fills in (+inf none);
// then each view's matches are checked against the same view at steps k − 1 and k + 1
// (stereo_motion.h) into
//   NNNN/disparity/cC_rR.pfm            the maps the renderers read (+inf unassigned: no
//                                        heuristic fill, colour matching covers those rays),
// and NNNN/transforms.json names them. Every file is written whole under a temporary name and
// renamed, and a step whose files exist is not matched again, so a killed run resumes where it
// stopped, and ranges of steps can run as separate jobs: a step's result depends only on the
// pictures of steps k − 1, k and k + 1, whichever job computes it.
struct StepDisparityOptions {
  // The per-step matching (its fill is always on: the filled values are the candidates).
  render::FieldDisparityOptions matching;
  StereoMotionOptions motion;
  // Off: each step's confirmed matches are its maps (per-frame matching only, as the thesis).
  bool stereo_motion = true;
};

struct StepDisparityReport {
  int step = 0;
  // Whether the per-frame matching ran now (false: its files were there).
  bool matched_now = false;
  // Summed over the views; the shares are of all pixels.
  double matched_fraction = 0;
  double given_fraction = 0;
  int removed = 0;
  int added = 0;
};

// Per-frame matching of step `step`, unless its files exist. Returns whether it ran.
bool MatchStep(const capture::FieldSteps& steps, int step, const StepDisparityOptions& options);

// The maps of step `step`: its matching and that of its neighbours (run first where missing),
// the stereo-motion check, the maps written and the step's transforms.json naming them. Throws
// InputError when a step's field is missing or corrupt.
StepDisparityReport FinishStep(const capture::FieldSteps& steps, int step,
                               const StepDisparityOptions& options);

// True when step `step`'s transforms.json names disparity maps that exist.
bool StepHasDisparities(const capture::FieldSteps& steps, int step);

}  // namespace rayset::video
