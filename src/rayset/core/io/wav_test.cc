#include "rayset/core/io/wav.h"

#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(WavTest, RoundTripsWithinHalfAStep) {
  MonoAudio audio;
  audio.sample_rate_hz = 44100;
  for (int i = 0; i < 1000; ++i) audio.samples.push_back(float(std::sin(0.05 * i) * 0.9));
  audio.samples.push_back(1.5f);  // clips
  const std::string path = TempPath("rayset_wav_roundtrip.wav");
  WriteWav(path, audio);
  EXPECT_EQ(std::filesystem::file_size(path), 44u + 2 * audio.samples.size());
  const MonoAudio back = ReadWav(path);
  EXPECT_EQ(back.sample_rate_hz, 44100);
  ASSERT_EQ(back.samples.size(), audio.samples.size());
  for (std::size_t i = 0; i + 1 < audio.samples.size(); ++i)
    EXPECT_NEAR(back.samples[i], audio.samples[i], 0.5 / 32767 + 1e-7);
  EXPECT_FLOAT_EQ(back.samples.back(), 1.0f);
}

// A write cut short (here by a file-size limit, as by a full disk) leaves the old file whole and
// no temporary behind.
TEST(WavTest, AWriteCutShortLeavesTheOldFileWhole) {
  namespace fs = std::filesystem;
  const std::string path = TempPath("rayset_wav_cut.wav");
  MonoAudio old_audio;
  old_audio.samples.assign(10, 0.5f);
  WriteWav(path, old_audio);
  const std::vector<float> old_samples = ReadWav(path).samples;
  MonoAudio audio;
  audio.samples.assign(100000, 0.25f);
  rlimit before{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &before), 0);
  rlimit cut = before;
  cut.rlim_cur = 4096;
  const auto handler = std::signal(SIGXFSZ, SIG_IGN);  // the write fails instead (EFBIG)
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &cut), 0);
  EXPECT_THROW(WriteWav(path, audio), InputError);
  setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, handler);
  EXPECT_EQ(ReadWav(path).samples, old_samples);
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_NE(entry.path().filename().string().rfind(".rayset_wav_cut", 0), 0u) << entry.path();
}

TEST(WavTest, ForeignAndTruncatedFilesAreNamed) {
  const std::string path = TempPath("rayset_wav_foreign.wav");
  std::ofstream(path) << "not a wave file at all";
  try {
    ReadWav(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a WAVE file"), std::string::npos) << e.what();
  }
  MonoAudio audio;
  audio.samples.assign(100, 0.25f);
  WriteWav(path, audio);
  std::filesystem::resize_file(path, 80);
  try {
    ReadWav(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rayset
