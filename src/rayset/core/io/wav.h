#pragma once

#include <string>
#include <vector>

namespace rayset {

// Mono audio: samples in [−1, 1] at `sample_rate_hz`.
struct MonoAudio {
  int sample_rate_hz = 48000;
  std::vector<float> samples;
};

// RIFF WAVE, 16-bit PCM, one channel; samples outside [−1, 1] clip. Written through a temporary
// renamed over `path` (core/io/atomic_file.h). Throws InputError when the file cannot be written.
void WriteWav(const std::string& path, const MonoAudio& audio);
// Reads a 16-bit PCM WAVE file; with several channels, the first. Throws InputError naming the
// file for a missing, truncated or foreign file.
MonoAudio ReadWav(const std::string& path);

}  // namespace rayset
