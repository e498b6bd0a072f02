#include "rayset/capture/rig.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"

namespace rayset::capture {
namespace {
namespace fs = std::filesystem;

class RigTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / "rig_test";
    fs::create_directories(dir_ / "cam");
    fs::create_directories(dir_ / "boards");
    WriteImage((dir_ / "cam" / "0001.png").string(), ImageU8(8, 6, 3));
    WriteImage((dir_ / "boards" / "b.png").string(), ImageU8(8, 6, 1));
  }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "rig.json").string();
    std::ofstream(path) << text;
    return path;
  }
  std::string Error(const std::string& text) {
    try {
      ReadRig(Write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

const char* kCalibration =
    R"("calibration": {"images": "boards/*.png", "board_inner_corners": [8, 5], "square": 0.03})";

TEST_F(RigTest, ReadsTheDesignExample) {
  const Rig rig = ReadRig(Write(std::string(R"({"fps": 29.97, "spacing": [0.3, 0.25],
      "interlaced": "bottom-first", )") +
                                kCalibration + R"(, "extra": 1,
      "cameras": [{"images": "cam/*.png", "grid": [1, 0]},
                  {"images": "cam/*.png", "grid": [0, 0], "fl_x": 400, "fl_y": 410,
                   "cx": 160, "cy": 120, "k1": -0.2}]})"));
  EXPECT_DOUBLE_EQ(rig.fps, 29.97);
  EXPECT_DOUBLE_EQ(rig.PictureRate(), 59.94);
  EXPECT_EQ(rig.interlacing, Interlacing::kBottomFirst);
  EXPECT_EQ(rig.cols, 2);
  EXPECT_EQ(rig.rows, 1);
  // Sorted into row-major grid order.
  EXPECT_EQ(rig.cameras[0].grid, (std::array<int, 2>{0, 0}));
  ASSERT_TRUE(rig.cameras[0].intrinsics.has_value());
  EXPECT_DOUBLE_EQ(rig.cameras[0].intrinsics->k1, -0.2);
  EXPECT_FALSE(rig.cameras[1].intrinsics.has_value());
  ASSERT_TRUE(rig.calibration.has_value());
  EXPECT_EQ(rig.calibration->images.size(), 1u);
  EXPECT_EQ(rig.calibration->inner_corners, (std::array<int, 2>{8, 5}));
  EXPECT_EQ(rig.CameraAt(1, 0), 1);
  EXPECT_EQ(rig.CameraAt(1, 1), -1);
}

TEST_F(RigTest, BadRigsGiveOneLineNamingTheProblem) {
  const std::string cams = R"("cameras": [{"images": "cam/*.png", "grid": [0, 0]},
                                          {"images": "cam/*.png", "grid": [1, 0]}])";
  const std::string good = std::string(R"({"fps": 30, "spacing": [0.1, 0.1], )") + kCalibration;
  EXPECT_NE(Error("{").find("malformed JSON"), std::string::npos);
  // A number beyond double's range (found by fuzz/rig_fuzzer.cc) escaped as nlohmann's
  // out_of_range, not InputError.
  EXPECT_NE(Error(R"({"fps": 1e999})").find("malformed JSON"), std::string::npos);
  EXPECT_NE(Error(R"({"spacing": [0.1, 0.1]})").find("missing 'fps'"), std::string::npos);
  EXPECT_NE(Error(R"({"fps": -2, "spacing": [0.1, 0.1]})").find("'fps' is -2, it must be > 0"),
            std::string::npos);
  EXPECT_NE(Error(R"({"fps": 30, "spacing": [0.1, 0]})").find("must be > 0"), std::string::npos);
  EXPECT_NE(Error(good + R"(, "interlaced": "odd", )" + cams + "}").find("\"odd\""),
            std::string::npos);
  EXPECT_NE(Error(good + R"(, "cameras": [{"images": "cam/*.png", "grid": [0, 0]},
      {"images": "cam/*.png", "grid": [0, 0]}]})")
                .find("two cameras sit at grid [0, 0]"),
            std::string::npos);
  EXPECT_NE(Error(good + R"(, "cameras": [{"images": "cam/*.png", "grid": [0, 0]},
      {"images": "cam/*.png", "grid": [1, 1]}]})")
                .find("not a grid: 2 cameras do not fill the 2x2 grid"),
            std::string::npos);
  EXPECT_NE(Error(good + R"(, "cameras": [{"images": "cam/*.png", "video": "a.mp4",
      "grid": [0, 0]}, {"images": "cam/*.png", "grid": [1, 0]}]})")
                .find("cameras[0]: give exactly one of 'video' and 'images'"),
            std::string::npos);
  EXPECT_NE(Error(good + R"(, "cameras": [{"video": "none.mp4", "grid": [0, 0]},
      {"images": "cam/*.png", "grid": [1, 0]}]})")
                .find("none.mp4 does not exist"),
            std::string::npos);
  EXPECT_NE(Error(R"({"fps": 30, "spacing": [0.1, 0.1], )" + cams + "}")
                .find("cameras[0]: no calibration"),
            std::string::npos);
  EXPECT_NE(Error(R"({"fps": 30, "spacing": [0.1, 0.1], "calibration": {"images": "x/*.png",
      "board_inner_corners": [8, 5], "square": 0.03}, )" +
                  cams + "}")
                .find("x/*.png' matches no file"),
            std::string::npos);
  EXPECT_NE(Error(good + R"(, "cameras": [{"images": "cam/*.png", "grid": [0, 0]}]})")
                .find("at least 2 cameras, it has 1"),
            std::string::npos);
}

}  // namespace
}  // namespace rayset::capture
