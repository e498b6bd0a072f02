#include "rayset/scene/rig_dataset.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/wav.h"
#include "rayset/scene/default_scene.h"

namespace rayset::scene {
namespace {

namespace fs = std::filesystem;

// A fresh empty folder with the dataset's folders made, as the CLI makes them.
std::string PreparedDir(const std::string& name, const SyntheticRig& rig,
                        const RigDatasetOptions& options) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const std::string& folder : RigDatasetFolders(rig, options, dir))
    fs::create_directories(folder);
  return dir;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

SyntheticRig SmallRig() {
  SyntheticRigOptions o;
  o.cols = 2;
  o.rows = 1;
  o.width = 48;
  o.height = 36;
  o.frames = 2;
  o.fps = 2;  // 1 s recordings: clicks come 0.25 to 0.9 s apart
  o.max_offset_s = 0.2;
  return MakeSyntheticRig(o);
}

TEST(RigDataset, WritesRecordingsBoardsAudioAndTheTruthOfTheRig) {
  DefaultSceneOptions scene_options;
  scene_options.moving = true;
  SceneSetup setup = MakeDefaultScene(scene_options);
  const SyntheticRig rig = SmallRig();
  RigDatasetOptions options;
  options.supersampling = 1;
  options.boards = 2;
  const std::string dir = PreparedDir("rig_dataset", rig, options);
  const RigDatasetSummary summary =
      WriteRigDataset(&setup.scene, setup.description, rig, options, dir);
  EXPECT_EQ(summary.boards, 2);

  const nlohmann::json rig_json = ReadJson(dir + "/RIG.json");
  ASSERT_EQ(rig_json["cameras"].size(), 2u);
  EXPECT_EQ(rig_json["calibration"]["images"], "boards/*.png");
  const nlohmann::json truth = ReadJson(dir + "/rig_truth.json");
  ASSERT_EQ(truth["cameras"].size(), 2u);
  double min_offset = 0, max_offset = 0;
  for (int i = 0; i < 2; ++i) {
    const SyntheticRigCamera& camera = rig.cameras[i];
    const std::string name = fmt::format("cam_{}_0", camera.grid[0]);
    EXPECT_EQ(rig_json["cameras"][i]["images"], name + "/*.png");
    EXPECT_DOUBLE_EQ(truth["cameras"][i]["offset_s"].get<double>(), camera.offset_s);
    EXPECT_DOUBLE_EQ(truth["cameras"][i]["offset_frames"].get<double>(), camera.offset_s * 2);
    for (int f = 0; f < 2; ++f) {
      const ImageU8 frame = ReadImageRgb(fmt::format("{}/{}/{:04d}.png", dir, name, f));
      EXPECT_EQ(frame.width(), 48);
      EXPECT_EQ(frame.height(), 36);
    }
    // Each track lasts as long as the camera's recording (2 frames at 2 fps).
    const MonoAudio audio = ReadWav(fmt::format("{}/audio/{}.wav", dir, name));
    EXPECT_NEAR(double(audio.samples.size()) / audio.sample_rate_hz, 1.0, 1e-3);
    min_offset = std::min(min_offset, camera.offset_s);
    max_offset = std::max(max_offset, camera.offset_s);
  }
  EXPECT_DOUBLE_EQ(summary.min_offset_s, min_offset);
  EXPECT_DOUBLE_EQ(summary.max_offset_s, max_offset);
  // The clicks cover every recording's span on the rig clock.
  const nlohmann::json& clicks = truth["audio"]["events_s"];
  ASSERT_FALSE(clicks.empty());
  EXPECT_GE(clicks.front().get<double>(), min_offset);
  EXPECT_LT(clicks.back().get<double>(), max_offset + 1.0);
  EXPECT_TRUE(fs::exists(dir + "/boards/01.png"));
  EXPECT_EQ(truth["board"]["images"].size(), 2u);
  EXPECT_TRUE(fs::exists(dir + "/truth_cameras.json"));
}

TEST(RigDataset, ABoardThatCannotBePlacedWritesNothing) {
  DefaultSceneOptions scene_options;
  SceneSetup setup = MakeDefaultScene(scene_options);
  const SyntheticRig rig = SmallRig();
  RigDatasetOptions options;
  // A card 3 squares wide and 61 tall: at 60 % of the width it cannot fit the height.
  options.board.inner_cols = 2;
  options.board.inner_rows = 60;
  const std::string dir = PreparedDir("rig_dataset_no_board", rig, options);
  EXPECT_THROW(WriteRigDataset(&setup.scene, setup.description, rig, options, dir), InputError);
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir))
    EXPECT_TRUE(entry.is_directory()) << entry.path();
}

}  // namespace
}  // namespace rayset::scene
