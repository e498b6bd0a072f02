#include "rayset/core/io/pfm.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace rayset {

ImageF ReadPfm(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  CheckInput(bool(file), "{}: cannot open", path);
  std::string magic;
  int width = 0, height = 0;
  double scale = 0;
  file >> magic >> width >> height >> scale;
  CheckInput(bool(file) && (magic == "Pf" || magic == "PF"), "{}: not a PFM file", path);
  CheckInput(width > 0 && height > 0 && width <= (1 << 16) && height <= (1 << 16) && scale != 0,
             "{}: bad PFM header ({}x{}, scale {})", path, width, height, scale);
  file.get();  // the single whitespace character that ends the header
  const int channels = magic == "PF" ? 3 : 1;
  ImageF image(width, height, channels);
  const bool swap = (scale < 0) != (std::endian::native == std::endian::little);
  std::vector<char> bytes(std::size_t(width) * channels * sizeof(float));
  for (int y = height - 1; y >= 0; --y) {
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
  std::ofstream file(path, std::ios::binary);
  CheckInput(bool(file), "{}: cannot write", path);
  file << (image.channels() == 3 ? "PF" : "Pf") << '\n'
       << image.width() << ' ' << image.height() << '\n'
       << "-1\n";
  const std::size_t row_bytes = std::size_t(image.width()) * image.channels() * sizeof(float);
  for (int y = image.height() - 1; y >= 0; --y)
    file.write(reinterpret_cast<const char*>(image.row(y)), std::streamsize(row_bytes));
  CheckInput(bool(file), "{}: write failed", path);
}

}  // namespace rayset
