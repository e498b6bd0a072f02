#include "rayset/capture/field_steps.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::capture {
namespace {
namespace fs = std::filesystem;

fs::path TestDir() {
  const fs::path dir = fs::path(testing::TempDir()) / "field_steps_test";
  fs::create_directories(dir);
  return dir;
}

TEST(FieldSteps, WrittenStepsReadBackWithTheirPathsResolved) {
  const fs::path dir = TestDir();
  FieldSteps steps;
  steps.fps = 25;
  steps.begin_s = 0.52;
  for (int k = 0; k < 3; ++k)
    steps.steps.push_back(
        {k, 0.52 + k / 25.0, {k, k + 1}, (dir / "000" / "transforms.json").string()});
  steps.steps[2].transforms = (dir / "0002" / "transforms.json").string();
  const std::string path = (dir / "steps.json").string();
  WriteFieldSteps(path, steps);

  const FieldSteps read = ReadFieldSteps(path);
  EXPECT_DOUBLE_EQ(read.fps, 25);
  EXPECT_DOUBLE_EQ(read.begin_s, 0.52);
  ASSERT_EQ(read.steps.size(), 3u);
  EXPECT_NEAR(read.end_s(), 0.52 + 2 / 25.0, 1e-12);
  EXPECT_EQ(read.steps[2].transforms, steps.steps[2].transforms);
  EXPECT_EQ(read.steps[1].pictures, (std::vector<int>{1, 2}));
  // Relative in the file, so that OUT can be moved.
  std::ifstream file(path);
  const std::string text((std::istreambuf_iterator<char>(file)), {});
  EXPECT_NE(text.find("\"0002/transforms.json\""), std::string::npos) << text;
}

TEST(FieldSteps, MalformedFilesAreOneLineErrors) {
  const fs::path dir = TestDir();
  const auto error_of = [&](const std::string& text) {
    const std::string path = (dir / "bad.json").string();
    std::ofstream(path) << text;
    try {
      ReadFieldSteps(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("{").find("malformed JSON"), std::string::npos);
  // A number beyond double's range (found by fuzz/rig_fuzzer.cc in RIG.json) escaped as nlohmann's
  // out_of_range.
  EXPECT_NE(error_of(R"({"fps": 1e999})").find("malformed JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"fps": 0, "begin_s": 0, "steps": []})").find("fps 0 must be positive"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"fps": 25, "begin_s": 0, "steps": []})").find("non-empty"),
            std::string::npos);
  // A step whose time is not begin_s + k / fps belongs to another recording.
  EXPECT_NE(error_of(R"({"fps": 25, "begin_s": 0, "steps": [{"step": 0, "time_s": 0.5,
                         "transforms": "0000/transforms.json"}]})")
                .find("not at begin_s + step / fps"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"fps": 25, "begin_s": 0, "steps": [{"step": 1, "time_s": 0,
                         "transforms": "a"}]})")
                .find("out of order"),
            std::string::npos);
  try {
    ReadFieldSteps((dir / "missing.json").string());
    ADD_FAILURE() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rayset video field"), std::string::npos);
  }
}

}  // namespace
}  // namespace rayset::capture
