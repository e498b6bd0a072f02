// ReadSupportRects (spiral/support_rect_json.h): the support-rectangle JSON of `spiral build`.
#include "fuzz_input.h"
#include "rayset/spiral/support_rect_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "rects.json", [](const std::string& path) {
    rayset::spiral::ReadSupportRects(path);
  });
}
