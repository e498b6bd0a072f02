#include "rayset/core/io/opencv_media.h"

#include "rayset/core/module_loader.h"

namespace rayset {

const OpenCvMedia& LoadOpenCvMedia() {
  using Entry = const OpenCvMedia* (*)();
  static const OpenCvMedia* const media =
      reinterpret_cast<Entry>(LoadModuleSymbol(RAYSET_OPENCV_MEDIA_MODULE, "rayset_opencv_media",
                                               "videos and images other than PNG and JPEG"))();
  return *media;
}

}  // namespace rayset
