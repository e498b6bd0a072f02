#include "rayset/video/novel_video.h"

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::video {
namespace {

capture::FieldSteps FourSteps() {
  capture::FieldSteps steps;
  steps.fps = 10;
  steps.begin_s = 1.0;
  for (int k = 0; k < 4; ++k) steps.steps.push_back({k, 1.0 + k / 10.0, {}, ""});
  return steps;
}

TEST(StepsAt, NearestStepOrTheTwoAroundTheTime) {
  const capture::FieldSteps steps = FourSteps();
  EXPECT_EQ(StepsAt(steps, 1.0, StepSampling::kNearest).first, 0);
  EXPECT_EQ(StepsAt(steps, 1.14, StepSampling::kNearest).first, 1);
  EXPECT_EQ(StepsAt(steps, 1.16, StepSampling::kNearest).first, 2);
  const StepsAtTime blend = StepsAt(steps, 1.125, StepSampling::kBlend);
  EXPECT_EQ(blend.first, 1);
  EXPECT_NEAR(blend.second_weight, 0.25, 1e-9);
  // On a step, that step alone; at the ends, the end steps.
  EXPECT_EQ(StepsAt(steps, 1.2, StepSampling::kBlend).second_weight, 0);
  EXPECT_EQ(StepsAt(steps, 1.3, StepSampling::kBlend).first, 3);
  EXPECT_EQ(StepsAt(steps, 1.32, StepSampling::kBlend).first, 3);
  EXPECT_EQ(StepsAt(steps, 0.95, StepSampling::kNearest).first, 0);
}

TEST(StepsAt, TimesOutsideTheRecordingAreErrors) {
  const capture::FieldSteps steps = FourSteps();
  for (const double t : {0.8, 1.5, std::nan("")}) {
    try {
      StepsAt(steps, t, StepSampling::kNearest);
      ADD_FAILURE() << t << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("outside the recording (1 s to 1.3 s)"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(ParseStepSampling("linear"), InputError);
}

}  // namespace
}  // namespace rayset::video
