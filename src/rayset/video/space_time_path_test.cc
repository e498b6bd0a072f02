#include "rayset/video/space_time_path.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::video {
namespace {
namespace fs = std::filesystem;

Intrinsics TestIntrinsics(double focal) {
  Intrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = k.fy = focal;
  k.cx = 32;
  k.cy = 24;
  return k;
}

SpaceTimeView Key(double x, double focal, double time_s) {
  Isometry3 pose = Isometry3::Identity();
  pose.translation() = Vec3(x, 0, 0);
  return {PinholeCamera(TestIntrinsics(focal), pose), time_s};
}

TEST(SpaceTimePath, PassesThroughItsKeysWithTimesAndFocalLengthsLinearBetween) {
  // Time runs forward, stops while the camera moves (bullet time), then runs backwards.
  const std::vector<SpaceTimeView> keys = {Key(0, 50, 1.0), Key(1, 70, 2.0), Key(2, 70, 2.0),
                                           Key(3, 50, 1.5)};
  const std::vector<SpaceTimeView> path = InterpolateSpaceTimePath(keys, 13);
  ASSERT_EQ(path.size(), 13u);
  // Frames 0, 4, 8, 12 sit on the keys.
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(path[4 * k].time_s, keys[k].time_s, 1e-12) << k;
    EXPECT_NEAR((path[4 * k].camera.center() - keys[k].camera.center()).norm(), 0, 1e-12) << k;
    EXPECT_NEAR(path[4 * k].camera.intrinsics().fx, keys[k].camera.intrinsics().fx, 1e-12);
  }
  EXPECT_NEAR(path[2].time_s, 1.5, 1e-12);
  EXPECT_NEAR(path[2].camera.intrinsics().fx, 60, 1e-12);
  EXPECT_NEAR(path[6].time_s, 2.0, 1e-12);               // the clock stopped
  EXPECT_NEAR(path[6].camera.center().x(), 1.5, 1e-12);  // the camera did not
  EXPECT_NEAR(path[10].time_s, 1.75, 1e-12);             // backwards
}

TEST(SpaceTimePath, RefusesTooFewKeysOrFramesAndMixedSizes) {
  EXPECT_THROW(InterpolateSpaceTimePath({Key(0, 50, 0)}, 10), InputError);
  EXPECT_THROW(InterpolateSpaceTimePath({Key(0, 50, 0), Key(1, 50, 1)}, 1), InputError);
  SpaceTimeView other = Key(1, 50, 1);
  Intrinsics k = TestIntrinsics(50);
  k.width = 32;
  other.camera = PinholeCamera(k, other.camera.world_from_cam());
  try {
    InterpolateSpaceTimePath({Key(0, 50, 0), other}, 10);
    ADD_FAILURE() << "mixed sizes accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one image size"), std::string::npos) << e.what();
  }
}

TEST(SpaceTimePath, CamerasFileNeedsATimeOnEveryFrame) {
  const fs::path dir = fs::path(testing::TempDir()) / "space_time_path_test";
  fs::create_directories(dir);
  const std::string identity = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
  const std::string good = (dir / "good.json").string(), bad = (dir / "bad.json").string();
  std::ofstream(good) << R"({"frames": [{"transform_matrix": )" << identity
                      << R"(, "time": 0.25}, {"transform_matrix": )" << identity
                      << R"(, "time": 0.5}]})";
  std::ofstream(bad) << R"({"frames": [{"transform_matrix": )" << identity
                     << R"(, "time": 0.25}, {"transform_matrix": )" << identity << "}]}";
  const std::vector<SpaceTimeView> views = ReadSpaceTimeViews(good, TestIntrinsics(40));
  ASSERT_EQ(views.size(), 2u);
  EXPECT_DOUBLE_EQ(views[1].time_s, 0.5);
  EXPECT_DOUBLE_EQ(views[1].camera.intrinsics().fx, 40);
  try {
    ReadSpaceTimeViews(bad, TestIntrinsics(40));
    ADD_FAILURE() << "a frame without a time was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1 has no 'time'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rayset::video
