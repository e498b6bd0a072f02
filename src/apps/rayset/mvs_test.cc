#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "apps/rayset/cli_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/io/transforms.h"

namespace rayset::cli {
namespace {

constexpr int kCols = 3, kRows = 2, kWidth = 64, kHeight = 48;
constexpr double kFocal = 60, kBaseline = 0.05;

// A 3 × 2 planar field of a layered random-dot scene: a background at disparity 2 and a
// rectangle at disparity 7 in front of it. Camera (c, r) sits at (c, r) · baseline in a world
// whose axes are the cameras' (x right, y down, looking along +z), so its pixel p sees the layer
// point p + d · (c, r) of camera (0, 0).
class MvsCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = testing::FreshTempDir(std::string(info->test_suite_name()) + "_" + info->name());
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> value(0, 255);
    const int margin = 24;
    ImageU8 textures[2] = {ImageU8(kWidth + 2 * margin, kHeight + 2 * margin, 3),
                           ImageU8(kWidth + 2 * margin, kHeight + 2 * margin, 3)};
    for (ImageU8& texture : textures)
      for (int y = 0; y < texture.height(); ++y)
        for (int x = 0; x < texture.width(); ++x)
          for (int c = 0; c < 3; ++c) texture.at(x, y, c) = std::uint8_t(value(rng));
    Intrinsics k;
    k.width = kWidth;
    k.height = kHeight;
    k.fx = k.fy = kFocal;
    k.cx = kWidth / 2.0;
    k.cy = kHeight / 2.0;
    field_.base_dir = dir_;
    field_.intrinsics = k;
    field_.field = FieldSurfaceSpec{};
    for (int r = 0; r < kRows; ++r)
      for (int c = 0; c < kCols; ++c) {
        ImageU8 image(kWidth, kHeight, 3);
        ImageF truth(kWidth, kHeight, 1);
        for (int y = 0; y < kHeight; ++y)
          for (int x = 0; x < kWidth; ++x) {
            const int u = x + 7 * c, v = y + 7 * r;
            const bool front = u >= 16 && u < 44 && v >= 12 && v < 36;
            const int d = front ? 7 : 2;
            const ImageU8& texture = textures[front ? 1 : 0];
            for (int ch = 0; ch < 3; ++ch)
              image.at(x, y, ch) = texture.at(x + d * c + margin, y + d * r + margin, ch);
            truth.at(x, y) = float(d);
          }
        CameraFrame frame;
        frame.image_path = JoinPath(dir_, std::to_string(r * kCols + c) + ".png");
        WriteImage(frame.image_path, image);
        Isometry3 pose = Isometry3::Identity();
        pose.translation() = Vec3(c * kBaseline, r * kBaseline, 0);
        frame.camera = PinholeCamera(k, pose);
        frame.grid = std::array<int, 2>{c, r};
        field_.frames.push_back(frame);
        truth_.push_back(std::move(truth));
      }
    json_ = JoinPath(dir_, "transforms.json");
    WriteTransforms(json_, field_);
  }

  std::string dir_, json_;
  CameraSet field_;
  std::vector<ImageF> truth_;
};

TEST_F(MvsCliTest, EveryViewGetsAnAccurateMapAndTheFieldNamesThem) {
  const std::string out = JoinPath(dir_, "out");
  // Both directions and the colour-only cost, as the library's random-dot test uses them (the
  // defaults are chosen for rendered scenes: multiview_matching.h).
  const auto result = testing::RunRayset("mvs " + json_ + " -o " + out +
                                         " --max-disp 11 --vertical --colour-weight 1 "
                                         "--census-weight 0 --truncation 20 --window-radius 2 "
                                         "--tolerance 0 --occlusion-cost 10");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const CameraSet written = ReadTransforms(JoinPath(out, "transforms.json"));
  ASSERT_EQ(written.frames.size(), field_.frames.size());
  for (std::size_t s = 0; s < written.frames.size(); ++s) {
    const CameraFrame& frame = written.frames[s];
    // Every path is relative to the output folder and lies inside it.
    EXPECT_FALSE(std::filesystem::path(frame.file_path).is_absolute()) << frame.file_path;
    EXPECT_EQ(std::filesystem::path(frame.file_path).string().rfind("..", 0), std::string::npos);
    ASSERT_TRUE(frame.grid.has_value());
    EXPECT_EQ(*frame.grid, *field_.frames[s].grid);
    const ImageU8 image = ReadImageRgb(frame.image_path),
                  original = ReadImageRgb(field_.frames[s].image_path);
    EXPECT_EQ(image.at(10, 10, 1), original.at(10, 10, 1));
    const ImageF map = ReadPfm(frame.disparity_path);
    ASSERT_EQ(map.width(), kWidth);
    int wrong = 0, missing = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        missing += !std::isfinite(map.at(x, y));
        wrong += std::isfinite(map.at(x, y)) && std::abs(map.at(x, y) - truth_[s].at(x, y)) > 1;
      }
    EXPECT_EQ(missing, 0) << "view " << s;
    EXPECT_LE(wrong, kWidth * kHeight * 2 / 100) << "view " << s;
  }
}

// No range to guess: by default it comes from sparse matches between the views and is
// reported; a range that cuts the scene off gets a warning.
TEST_F(MvsCliTest, TheRangeComesFromTheDataAndAShortOneIsNamed) {
  const std::string out = JoinPath(dir_, "auto");
  const auto result = testing::RunRayset("mvs " + json_ + " -o " + out +
                                         " --vertical --colour-weight 1 --census-weight 0 "
                                         "--truncation 20 --tolerance 0 --occlusion-cost 10");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::size_t at = result.output.find("disparity range 0–");
  ASSERT_NE(at, std::string::npos) << result.output;
  const int max = std::stoi(result.output.substr(at + std::string("disparity range 0–").size()));
  EXPECT_GE(max, 7);
  EXPECT_LE(max, 16);
  EXPECT_EQ(result.output.find("warning"), std::string::npos) << result.output;
  for (int s = 0; s < kCols * kRows; ++s) {
    const ImageF map = ReadPfm(JoinPath(out, fmt::format("{:04d}_disparity.pfm", s)));
    int wrong = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) wrong += !(std::abs(map.at(x, y) - truth_[s].at(x, y)) <= 1);
    EXPECT_LE(wrong, kWidth * kHeight * 3 / 100) << "view " << s;
  }

  // The rectangle at 7 px lies beyond --max-disp 4: its matches pile up at the end.
  const auto short_range =
      testing::RunRayset("mvs " + json_ + " -o " + JoinPath(dir_, "short") + " --max-disp 4");
  ASSERT_EQ(short_range.exit_code, 0) << short_range.output;
  EXPECT_NE(short_range.output.find("disparity range 0–4 px (given)"), std::string::npos)
      << short_range.output;
  EXPECT_NE(short_range.output.find("lie at the range's end (disparity ≥ 3 of 0–4): the scene may "
                                    "need a larger --max-disp"),
            std::string::npos)
      << short_range.output;
}

TEST_F(MvsCliTest, NoTextureAndAnAutomaticRangeIsAnError) {
  CameraSet flat = field_;
  const std::string grey = JoinPath(dir_, "grey.png");
  WriteImage(grey, ImageU8(kWidth, kHeight, 3, 128));
  for (CameraFrame& frame : flat.frames) frame.image_path = grey;
  const std::string path = JoinPath(dir_, "flat.json");
  WriteTransforms(path, flat);
  testing::ExpectOneLineError("mvs " + path + " -o " + JoinPath(dir_, "flat_out"),
                              "too little texture to find the disparity range");
  testing::ExpectOneLineError(
      "mvs " + path + " -o " + JoinPath(dir_, "flat_out") + " --max-disp auto",
      "too little texture to find the disparity range");
  testing::ExpectOneLineError("mvs " + json_ + " -o " + JoinPath(dir_, "x") + " --max-disp lots",
                              "--max-disp lots: give a whole number of pixels or auto");
}

TEST_F(MvsCliTest, NoFillLeavesInfinity) {
  const std::string out = JoinPath(dir_, "out");
  const auto result =
      testing::RunRayset("mvs " + json_ + " -o " + out + " --max-disp 11 --no-fill");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // View (0, 0) sees its top-left corner in no other view: no match there.
  EXPECT_TRUE(std::isinf(ReadPfm(JoinPath(out, "0000_disparity.pfm")).at(0, 0)));
}

TEST_F(MvsCliTest, BadInputIsOneLineAndExitCodeTwo) {
  const std::string out = JoinPath(dir_, "out");
  auto write_variant = [&](const std::string& name, const auto& change) {
    CameraSet variant = field_;
    change(variant);
    const std::string path = JoinPath(dir_, name);
    WriteTransforms(path, variant);
    return path;
  };
  const std::string off_grid = write_variant("off_grid.json", [](CameraSet& set) {
    Isometry3 pose = set.frames[4].camera.world_from_cam();
    pose.translation().x() += 0.3 * kBaseline;
    set.frames[4].camera = PinholeCamera(set.intrinsics, pose);
  });
  const std::string turned = write_variant("turned.json", [](CameraSet& set) {
    Isometry3 pose = set.frames[1].camera.world_from_cam();
    pose.linear() = Eigen::AngleAxisd(0.05, Vec3::UnitY()).toRotationMatrix();
    set.frames[1].camera = PinholeCamera(set.intrinsics, pose);
  });
  const std::string wrong_cell = write_variant("wrong_cell.json", [](CameraSet& set) {
    set.frames[2].grid = std::array<int, 2>{0, 1};
  });
  const std::string missing = write_variant("missing.json", [&](CameraSet& set) {
    set.frames[3].image_path = JoinPath(dir_, "nowhere.png");
  });
  const std::string small = JoinPath(dir_, "small.png");
  WriteImage(small, ImageU8(kWidth / 2, kHeight, 3));
  const std::string mixed =
      write_variant("mixed.json", [&](CameraSet& set) { set.frames[5].image_path = small; });
  const std::string single =
      write_variant("single.json", [](CameraSet& set) { set.frames.resize(1); });
  const std::string malformed = JoinPath(dir_, "malformed.json");
  std::FILE* file = std::fopen(malformed.c_str(), "w");
  std::fputs("{\"frames\": [", file);
  std::fclose(file);

  // Each bad command and what its message must name.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"mvs " + off_grid + " -o " + out, "grid"},             // a centre off the grid
      {"mvs " + turned + " -o " + out, "rotated"},            // a camera turned
      {"mvs " + wrong_cell + " -o " + out, "cell"},           // a grid cell against its centre
      {"mvs " + missing + " -o " + out, "nowhere.png"},       // an image missing
      {"mvs " + mixed + " -o " + out, "frame 5 is 32x48"},    // images of mixed sizes
      {"mvs " + single + " -o " + out, "1"},                  // one view only
      {"mvs " + malformed + " -o " + out, "malformed.json"},  // malformed JSON
      {"mvs " + JoinPath(dir_, "none.json") + " -o " + out, "none.json"},  // no such file
      {"mvs " + json_ + " -o " + dir_, "is an input"},  // would overwrite the field
      {"mvs " + json_ + " -o " + out + " --max-disp 60 --vertical", "60"},  // wider than views
      {"mvs " + json_ + " -o " + out + " --min-disp 5 --max-disp 5", "5"},  // empty range
      {"mvs " + json_, "--output is required"},                             // no output
  };
  for (const auto& [args, needle] : bad) {
    testing::ExpectOneLineError(args, needle);
  }
  EXPECT_FALSE(std::filesystem::exists(JoinPath(out, "transforms.json")));
}

}  // namespace
}  // namespace rayset::cli
