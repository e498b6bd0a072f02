#include "rayset/capture/background.h"

#include <algorithm>
#include <vector>

#include "rayset/core/error.h"

namespace rayset::capture {

ImageU8 MedianPicture(PictureSequence& pictures, int count, int samples) {
  count = std::min(count, pictures.num_pictures());
  CheckInput(count >= 1 && samples >= 1, "{}: no pictures to take a median of", pictures.name());
  samples = std::min(samples, count);
  std::vector<ImageU8> taken;
  for (int s = 0; s < samples; ++s)
    taken.push_back(pictures.Picture(int((std::int64_t(s) * count + count / 2) / samples)));
  const int w = taken[0].width(), h = taken[0].height(), c = taken[0].channels();
  ImageU8 median(w, h, c);
  std::vector<std::uint8_t> values(samples);
  for (int y = 0; y < h; ++y)
    for (int i = 0; i < w * c; ++i) {
      for (int s = 0; s < samples; ++s) values[s] = taken[s].row(y)[i];
      std::nth_element(values.begin(), values.begin() + samples / 2, values.end());
      median.row(y)[i] = values[samples / 2];
    }
  return median;
}

}  // namespace rayset::capture
