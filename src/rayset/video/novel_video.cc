#include "rayset/video/novel_video.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/error.h"
#include "rayset/render/camera_field_views.h"

namespace rayset::video {

const char* ToString(StepSampling sampling) {
  return sampling == StepSampling::kNearest ? "nearest" : "blend";
}

StepSampling ParseStepSampling(const std::string& name) {
  if (name == "nearest") return StepSampling::kNearest;
  if (name == "blend") return StepSampling::kBlend;
  throw InputError("time sampling '" + name + "' is not one of nearest, blend");
}

StepsAtTime StepsAt(const capture::FieldSteps& steps, double time_s, StepSampling sampling) {
  const double frame_s = 1 / steps.fps;
  CheckInput(std::isfinite(time_s) && time_s >= steps.begin_s - frame_s &&
                 time_s <= steps.end_s() + frame_s,
             "time {} s is outside the recording ({:.4g} s to {:.4g} s)", time_s, steps.begin_s,
             steps.end_s());
  const int last = int(steps.steps.size()) - 1;
  const double position = std::clamp((time_s - steps.begin_s) * steps.fps, 0.0, double(last));
  if (sampling == StepSampling::kNearest) return {int(std::lround(position)), 0};
  const int first = std::min(int(std::floor(position)), std::max(last - 1, 0));
  const double weight = last > 0 ? position - first : 0;
  // A time on a step needs that step alone.
  if (weight < 1e-9) return {first, 0};
  if (weight > 1 - 1e-9) return {first + 1, 0};
  return {first, weight};
}

struct NovelVideoRenderer::LoadedStep {
  int step = -1;
  render::CameraField field;
};

struct NovelVideoRenderer::LastView {
  PinholeCamera camera;
  int step = -1;
  render::FieldRendering rendering;
};

NovelVideoRenderer::NovelVideoRenderer(capture::FieldSteps steps, NovelVideoOptions options)
    : steps_(std::move(steps)), options_(std::move(options)) {
  options_.render.Check();
  options_.moved.Check();
}

NovelVideoRenderer::~NovelVideoRenderer() = default;

const render::CameraField& NovelVideoRenderer::Field(int step) {
  for (const std::unique_ptr<LoadedStep>& loaded : recent_)
    if (loaded && loaded->step == step) return loaded->field;
  // The older of the two makes room (the objects stay where they are: references to the newer
  // one hold).
  std::swap(recent_[0], recent_[1]);
  recent_[1] = std::make_unique<LoadedStep>(
      LoadedStep{step, render::LoadCameraField(steps_.steps[step].transforms)});
  const render::CameraField& field = recent_[1]->field;
  CheckInput(!render::NeedsDisparities(options_.render.method) || field.has_disparities(),
             "{}: the {} method needs disparity maps and time step {} has none (run `rayset "
             "video depth` first)",
             steps_.steps[step].transforms, render::ToString(options_.render.method), step);
  return field;
}

namespace {

bool SameCamera(const PinholeCamera& a, const PinholeCamera& b) {
  const Intrinsics &p = a.intrinsics(), &q = b.intrinsics();
  return p.width == q.width && p.height == q.height && p.fx == q.fx && p.fy == q.fy &&
         p.cx == q.cx && p.cy == q.cy && a.world_from_cam().matrix() == b.world_from_cam().matrix();
}

// `first` blended towards `second` by weight `w`; where one has no data the other stands alone.
void Blend(const render::FieldRendering& second, float w, render::FieldRendering* first) {
  for (int y = 0; y < first->color.height(); ++y)
    for (int x = 0; x < first->color.width(); ++x) {
      const bool a = !first->no_data.at(x, y), b = !second.no_data.at(x, y);
      for (int c = 0; c < first->color.channels(); ++c) {
        float& out = first->color.at(x, y, c);
        const float other = second.color.at(x, y, c);
        out = a && b ? out + (other - out) * w : (a ? out : other);
      }
      first->no_data.at(x, y) = !a && !b;
      first->holes.at(x, y) = first->holes.at(x, y) && second.holes.at(x, y);
    }
}

render::FieldRendering Copy(const render::FieldRendering& r) {
  return {r.color.Clone(), r.holes.Clone(), r.no_data.Clone()};
}

}  // namespace

render::FieldRendering NovelVideoRenderer::Render(const SpaceTimeView& view) {
  const StepsAtTime at = StepsAt(steps_, view.time_s, options_.sampling);
  last_redrawn_fraction_ = 1;
  if (at.second_weight > 0) {
    last_.reset();
    render::FieldRendering first =
        render::RenderCameraField(Field(at.first), view.camera, options_.render);
    Blend(render::RenderCameraField(Field(at.first + 1), view.camera, options_.render),
          float(at.second_weight), &first);
    return first;
  }
  const render::CameraField& field = Field(at.first);
  render::FieldRendering rendering;
  if (options_.redraw_moved && last_ && SameCamera(last_->camera, view.camera)) {
    if (last_->step == at.first) {
      last_redrawn_fraction_ = 0;
      return Copy(last_->rendering);
    }
    const render::CameraField& before = Field(last_->step);
    const ImageU8 redraw =
        PixelsToRedraw(before, field, view.camera,
                       render::ResolveDisparityRange(field, options_.render), options_.moved);
    last_redrawn_fraction_ = RedrawFraction(redraw);
    rendering = render::RenderCameraFieldWhere(field, view.camera, options_.render, redraw,
                                               last_->rendering);
  } else {
    rendering = render::RenderCameraField(field, view.camera, options_.render);
  }
  if (options_.redraw_moved)
    last_ = std::make_unique<LastView>(LastView{view.camera, at.first, Copy(rendering)});
  return rendering;
}

}  // namespace rayset::video
