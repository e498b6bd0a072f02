#include "rayset/video/optical_flow.h"

#include "rayset/core/module_loader.h"

namespace rayset::video {

const OpticalFlow& LoadOpticalFlow() {
  using Entry = const OpticalFlow* (*)();
  static const OpticalFlow* const flow = reinterpret_cast<Entry>(LoadModuleSymbol(
      RAYSET_OPTICAL_FLOW_MODULE, "rayset_optical_flow", "the stereo-motion check"))();
  return *flow;
}

}  // namespace rayset::video
