#include "rayset/core/io/wav.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"

namespace rayset {
namespace {

void Put16(std::string* out, std::uint16_t v) {
  out->push_back(char(v & 0xff));
  out->push_back(char(v >> 8));
}

void Put32(std::string* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(char((v >> (8 * i)) & 0xff));
}

std::uint32_t Get(const std::string& data, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= std::uint32_t(std::uint8_t(data[at + i])) << (8 * i);
  return v;
}

}  // namespace

void WriteWav(const std::string& path, const MonoAudio& audio) {
  CheckInput(audio.sample_rate_hz > 0, "{}: sample rate {} Hz must be positive", path,
             audio.sample_rate_hz);
  const auto data_bytes = std::uint32_t(2 * audio.samples.size());
  std::string bytes;
  bytes.reserve(44 + data_bytes);
  bytes += "RIFF";
  Put32(&bytes, 36 + data_bytes);
  bytes += "WAVEfmt ";
  Put32(&bytes, 16);
  Put16(&bytes, 1);  // PCM
  Put16(&bytes, 1);  // one channel
  Put32(&bytes, std::uint32_t(audio.sample_rate_hz));
  Put32(&bytes, std::uint32_t(2 * audio.sample_rate_hz));  // bytes per second
  Put16(&bytes, 2);                                        // bytes per frame
  Put16(&bytes, 16);                                       // bits per sample
  bytes += "data";
  Put32(&bytes, data_bytes);
  for (const float sample : audio.samples) {
    const double clipped = std::fmax(-1.0, std::fmin(1.0, double(sample)));
    Put16(&bytes, std::uint16_t(std::int16_t(std::lround(clipped * 32767))));
  }
  WriteFileAtomically(path, bytes);
}

MonoAudio ReadWav(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  CheckInput(in.good(), "{}: no such file", path);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CheckInput(
      data.size() >= 12 && data.compare(0, 4, "RIFF") == 0 && data.compare(8, 4, "WAVE") == 0,
      "{}: not a WAVE file", path);
  MonoAudio audio;
  int channels = 0;
  bool have_format = false;
  for (std::size_t at = 12; at + 8 <= data.size();) {
    const std::string id = data.substr(at, 4);
    const std::uint32_t size = Get(data, at + 4, 4);
    const std::size_t body = at + 8;
    CheckInput(body + size <= data.size(), "{}: truncated '{}' chunk", path, id);
    if (id == "fmt ") {
      CheckInput(size >= 16 && Get(data, body, 2) == 1 && Get(data, body + 14, 2) == 16,
                 "{}: only 16-bit PCM WAVE files are read", path);
      channels = int(Get(data, body + 2, 2));
      audio.sample_rate_hz = int(Get(data, body + 4, 4));
      CheckInput(channels >= 1 && audio.sample_rate_hz > 0, "{}: bad format chunk", path);
      have_format = true;
    } else if (id == "data") {
      CheckInput(have_format, "{}: data before the format chunk", path);
      const std::size_t frames = size / (2 * std::size_t(channels));
      audio.samples.resize(frames);
      for (std::size_t i = 0; i < frames; ++i)
        audio.samples[i] = float(std::int16_t(Get(data, body + 2 * channels * i, 2))) / 32767.0f;
      return audio;
    }
    at = body + size + (size & 1);
  }
  throw InputError(fmt::format("{}: no audio data", path));
}

}  // namespace rayset
