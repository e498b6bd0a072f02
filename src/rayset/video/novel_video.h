#pragma once

#include <memory>
#include <string>

#include "rayset/capture/field_steps.h"
#include "rayset/render/camera_field_render.h"
#include "rayset/video/moved_pixels.h"
#include "rayset/video/space_time_path.h"

namespace rayset::video {

// How a wanted time between two time steps is shown: by the nearer step, or by the renderings
// of both, blended by the time's position between them.
enum class StepSampling { kNearest, kBlend };
const char* ToString(StepSampling sampling);
// Throws InputError for a name other than "nearest" or "blend".
StepSampling ParseStepSampling(const std::string& name);

// The steps a wanted time draws on: `first` alone, or `first` and `first + 1` with weight
// `second_weight` on the second.
struct StepsAtTime {
  int first = 0;
  double second_weight = 0;
};
// Throws InputError for a time outside [steps.begin_s, steps.end_s()] (a frame's width of slack
// at each end).
StepsAtTime StepsAt(const capture::FieldSteps& steps, double time_s, StepSampling sampling);

// Novel views of a dynamic scene (thesis 6.5.5): each wanted view rendered from the camera field
// of its time (its step's transforms.json, with the step's disparity maps when it has them) by
// any method of render/camera_field_render.h. The fields of the last two steps used are kept,
// so a path through time loads each step once.
//
// With `redraw_moved` (7.2.2, last paragraph; off by default: on the built-in moving scene most
// of the picture moves, and finding the pixels costs more than it saves), a view whose camera is
// the previous view's (a still camera) is not rendered from scratch: at the previous view's step it
// is that view, and at another step only the pixels that can see a change between the two steps'
// pictures are rendered again (moved_pixels.h), the others keep the previous colour.
struct NovelVideoOptions {
  render::FieldRenderOptions render;
  StepSampling sampling = StepSampling::kNearest;
  bool redraw_moved = false;
  MovedPixelOptions moved;
};

class NovelVideoRenderer {
 public:
  NovelVideoRenderer(capture::FieldSteps steps, NovelVideoOptions options);
  ~NovelVideoRenderer();

  const capture::FieldSteps& steps() const { return steps_; }
  // Throws InputError for a time outside the recording, or a step whose field is missing,
  // corrupt, or (for methods that need them) without disparity maps.
  render::FieldRendering Render(const SpaceTimeView& view);
  // The share of the pixels the last Render() drew (1 for a view rendered from scratch).
  double last_redrawn_fraction() const { return last_redrawn_fraction_; }

 private:
  struct LoadedStep;
  struct LastView;
  const render::CameraField& Field(int step);

  capture::FieldSteps steps_;
  NovelVideoOptions options_;
  std::unique_ptr<LoadedStep> recent_[2];
  std::unique_ptr<LastView> last_;
  double last_redrawn_fraction_ = 1;
};

}  // namespace rayset::video
