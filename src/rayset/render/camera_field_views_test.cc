#include "rayset/render/camera_field_views.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/render/synthetic_field.h"

namespace rayset::render {
namespace {

namespace fs = std::filesystem;

Intrinsics Tiny() {
  Intrinsics k;
  k.width = 40;
  k.height = 30;
  k.fx = k.fy = 30;
  k.cx = 20;
  k.cy = 15;
  return k;
}

std::string FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rayset_field_views_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

void WriteJson(const std::string& path, const nlohmann::json& json) {
  std::ofstream(path) << json.dump(2);
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadCameraField(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CameraFieldViews, WriteThenLoadKeepsViewsGridAndDisparities) {
  const CameraField field =
      MakeSyntheticField(SyntheticFieldScene::Layers(), PlanarGridCameras(3, 2, 0.4, Tiny()), true);
  const std::string path = WriteCameraField(field, FreshDir("roundtrip"));
  const CameraField loaded = LoadCameraField(path);
  ASSERT_EQ(loaded.columns(), 3);
  ASSERT_EQ(loaded.rows(), 2);
  EXPECT_TRUE(loaded.has_disparities());
  EXPECT_NEAR(loaded.baseline(), 0.4, 1e-9);
  // Disparity d = f b / z: the background plane at z = 12 gives 30 · 0.4 / 12 = 1 px.
  EXPECT_NEAR(loaded.min_disparity_px(), 1.0, 1e-5);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR((loaded.view(c, r).camera.center() - Vec3(0.4 * c, 0.4 * r, 0)).norm(), 0, 1e-9);
      EXPECT_EQ(U8FromUnit(loaded.view(c, r).color).at(7, 9, 1),
                U8FromUnit(field.view(c, r).color).at(7, 9, 1));
      EXPECT_FLOAT_EQ(loaded.view(c, r).disparity.at(11, 4), field.view(c, r).disparity.at(11, 4));
    }
  EXPECT_NE(loaded.layout().report[1].find("given"), std::string::npos);
}

TEST(CameraFieldViews, InfersTheGridWithoutTheRaysetBlock) {
  const CameraField field = MakeSyntheticField(SyntheticFieldScene::Layers(),
                                               PlanarGridCameras(2, 2, 0.4, Tiny()), false);
  const std::string path = WriteCameraField(field, FreshDir("infer"));
  nlohmann::json json = ReadJson(path);
  json.erase("rayset");
  for (auto& frame : json["frames"]) frame.erase("rayset");
  WriteJson(path, json);
  const CameraField loaded = LoadCameraField(path);
  EXPECT_EQ(loaded.columns(), 2);
  EXPECT_FALSE(loaded.has_disparities());
  EXPECT_NE(loaded.layout().report[0].find("inferred"), std::string::npos);
  EXPECT_NE(loaded.layout().report[1].find("inferred"), std::string::npos);
}

TEST(CameraFieldViews, BadFieldsGiveClearErrors) {
  const CameraField field =
      MakeSyntheticField(SyntheticFieldScene::Layers(), PlanarGridCameras(2, 2, 0.4, Tiny()), true);
  const std::string dir = FreshDir("bad");
  const std::string path = WriteCameraField(field, dir);
  const nlohmann::json good = ReadJson(path);

  // Mixed image sizes: one frame 20x15 (its intrinsics say so too).
  nlohmann::json json = good;
  json["frames"][1]["w"] = 20;
  json["frames"][1]["h"] = 15;
  WriteImage((fs::path(dir) / "small.png").string(), ImageU8(20, 15, 3, 9));
  json["frames"][1]["file_path"] = "small.png";
  WriteJson(path, json);
  EXPECT_NE(ErrorOf(path).find("mixed image sizes"), std::string::npos) << ErrorOf(path);

  // Disparity maps for some frames only.
  json = good;
  json["frames"][2]["rayset"].erase("disparity");
  WriteJson(path, json);
  EXPECT_NE(ErrorOf(path).find("3 of 4"), std::string::npos) << ErrorOf(path);

  // A missing image.
  json = good;
  json["frames"][3]["file_path"] = "nothere.png";
  WriteJson(path, json);
  EXPECT_NE(ErrorOf(path).find("nothere.png"), std::string::npos) << ErrorOf(path);

  // A camera moved off its grid point by half a step.
  json = good;
  json["frames"][3]["transform_matrix"][0][3] = 0.6;
  WriteJson(path, json);
  EXPECT_NE(ErrorOf(path).find("grid steps from its grid point"), std::string::npos)
      << ErrorOf(path);
}

}  // namespace
}  // namespace rayset::render
