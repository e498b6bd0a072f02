#include "rayset/capture/rotations_from_matches.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "rayset/capture/testing.h"
#include "rayset/core/error.h"

namespace rayset::capture {
namespace {

// Rotations up to ±2° on every axis of a 3x3 rig in front of the built-in scene, with and
// without distortion: every camera within 0.2° of the truth after the global rotation.
TEST(RotationsFromMatchesTest, RecoversSmallRotationsOfAThreeByThreeRig) {
  for (const auto& [intrinsics, seed] :
       {std::pair(testing::CentredIntrinsics(320, 240, 280), 3u),
        std::pair(testing::CentredIntrinsics(320, 240, 280, -0.2, 0.1), 11u)}) {
    const testing::RenderedRig rendered = testing::RenderStaticRig(3, 3, 0.1, intrinsics, 2, seed);
    const std::vector<Intrinsics> calib(rendered.pictures.size(), intrinsics);
    const RotationEstimate estimate =
        RotationsFromMatches(rendered.rig, rendered.pictures, calib, {});
    const double error = testing::MaxRotationErrorDeg(estimate.rig_from_cam, rendered.rig_from_cam);
    double raw = 0;
    for (std::size_t i = 0; i < rendered.rig_from_cam.size(); ++i)
      raw = std::max(
          raw, Eigen::AngleAxisd(rendered.rig_from_cam[i].transpose() * estimate.rig_from_cam[i])
                       .angle() *
                   180 / M_PI);
    std::printf(
        "matches: k1 %.2f: max error %.3f deg after the global rotation, %.3f deg "
        "without; epipolar RMS %.3f px, %zu pairs\n",
        intrinsics.k1, error, raw, estimate.rms_px, estimate.pairs.size());
    EXPECT_LT(error, 0.2);
    EXPECT_LT(estimate.rms_px, 0.5);
    EXPECT_EQ(estimate.pairs.size(), 20u);  // 12 edges and 8 diagonals of a 3x3 grid
  }
}

TEST(RotationsFromMatchesTest, BlankPicturesAreAnError) {
  testing::RenderedRig rendered =
      testing::RenderStaticRig(2, 1, 0.1, testing::CentredIntrinsics(320, 240, 280), 1, 5);
  for (ImageU8& p : rendered.pictures) p.Fill(90);
  try {
    RotationsFromMatches(
        rendered.rig, rendered.pictures,
        {testing::CentredIntrinsics(320, 240, 280), testing::CentredIntrinsics(320, 240, 280)}, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera [0, 0] shares fewer than 15 feature matches"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rayset::capture
