// The wanted views of `rayset video run` (video/space_time_path.h): a CAMS.json read by
// ReadSpaceTimeViews, and as --path keys the path InterpolateSpaceTimePath makes through them.
#include "fuzz_input.h"
#include "rayset/video/space_time_path.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "CAMS.json", [](const std::string& path) {
    rayset::video::InterpolateSpaceTimePath(
        rayset::video::ReadSpaceTimeViews(path, rayset::fuzz::SmallIntrinsics()), 9);
  });
}
