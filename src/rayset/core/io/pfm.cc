#include "rayset/core/io/pfm.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "rayset/core/io/atomic_file.h"
#include "rayset/core/limits.h"

namespace rayset {

ImageF ReadPfm(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  CheckInput(bool(file), "{}: cannot open", path);
  std::string magic;
  std::int64_t width = 0, height = 0;
  double scale = 0;
  file >> magic >> width >> height >> scale;
  CheckInput(bool(file) && (magic == "Pf" || magic == "PF"), "{}: not a PFM file", path);
  CheckInput(std::isfinite(scale) && scale != 0, "{}: bad PFM scale {}", path, scale);
  CheckImageSize(width, height, path);
  file.get();  // the single whitespace character that ends the header
  const int channels = magic == "PF" ? 3 : 1;
  // The header's size against the bytes that follow it, before allocating: a header may
  // announce more than the file holds.
  const std::streamoff data_start = file.tellg();
  file.seekg(0, std::ios::end);
  const std::int64_t data_bytes = std::int64_t(file.tellg() - data_start);
  file.seekg(data_start);
  const std::int64_t expected_bytes = width * height * channels * std::int64_t(sizeof(float));
  CheckInput(data_bytes >= expected_bytes,
             "{}: truncated PFM data ({}x{}x{} floats need {} bytes, the file holds {})", path,
             width, height, channels, expected_bytes, data_bytes);
  ImageF image(int(width), int(height), channels);
  const bool swap = (scale < 0) != (std::endian::native == std::endian::little);
  std::vector<char> bytes(std::size_t(width) * channels * sizeof(float));
  for (int y = int(height) - 1; y >= 0; --y) {
    file.read(bytes.data(), std::streamsize(bytes.size()));
    CheckInput(file.gcount() == std::streamsize(bytes.size()), "{}: truncated PFM data", path);
    if (swap)
      for (std::size_t i = 0; i < bytes.size(); i += 4) {
        std::swap(bytes[i], bytes[i + 3]);
        std::swap(bytes[i + 1], bytes[i + 2]);
      }
    std::memcpy(image.row(y), bytes.data(), bytes.size());
  }
  return image;
}

void WritePfm(const std::string& path, const ImageF& image) {
  CheckInput(image.channels() == 1 || image.channels() == 3,
             "{}: PFM holds 1 or 3 channels, not {}", path, image.channels());
  CheckInput(!image.empty(), "{}: cannot write an empty image", path);
  static_assert(std::endian::native == std::endian::little, "PFM writer assumes little-endian");
  AtomicFile output(path);
  std::ofstream& file = output.OpenStream();
  file << (image.channels() == 3 ? "PF" : "Pf") << '\n'
       << image.width() << ' ' << image.height() << '\n'
       << "-1\n";
  const std::size_t row_bytes = std::size_t(image.width()) * image.channels() * sizeof(float);
  for (int y = image.height() - 1; y >= 0; --y)
    file.write(reinterpret_cast<const char*>(image.row(y)), std::streamsize(row_bytes));
  output.Commit();
}

}  // namespace rayset
