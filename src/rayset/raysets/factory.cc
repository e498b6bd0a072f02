#include "rayset/raysets/factory.h"

#include <string>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/camera_field.h"
#include "rayset/raysets/concentric_mosaic.h"
#include "rayset/raysets/light_slab.h"
#include "rayset/raysets/object_image.h"
#include "rayset/raysets/occm.h"
#include "rayset/raysets/panorama.h"
#include "rayset/raysets/parallel.h"
#include "rayset/raysets/perspective.h"
#include "rayset/raysets/spiral_texture.h"
#include "rayset/raysets/strip.h"

namespace rayset::raysets {

namespace {

std::unique_ptr<Rayset> FromCheckedJson(const nlohmann::json& json) {
  CheckInput(json.is_object() && json.contains("type") && json.at("type").is_string(),
             "rayset description must be an object with a string 'type'");
  const std::string type = json.at("type").get<std::string>();
  if (type == PerspectiveImage::kType)
    return std::make_unique<PerspectiveImage>(PerspectiveImage::FromJson(json));
  if (type == ParallelImage::kType)
    return std::make_unique<ParallelImage>(ParallelImage::FromJson(json));
  if (type == ObjectImage::kType) return std::make_unique<ObjectImage>(ObjectImage::FromJson(json));
  if (type == CylindricalPanorama::kType)
    return std::make_unique<CylindricalPanorama>(CylindricalPanorama::FromJson(json));
  if (type == StripImage::kType) return std::make_unique<StripImage>(StripImage::FromJson(json));
  if (type == LightSlab::kType) return std::make_unique<LightSlab>(LightSlab::FromJson(json));
  if (type == ConcentricMosaic::kType)
    return std::make_unique<ConcentricMosaic>(ConcentricMosaic::FromJson(json));
  if (type == OccmRayset::kType) return std::make_unique<OccmRayset>(OccmRayset::FromJson(json));
  if (type == SpiralTexture::kType)
    return std::make_unique<SpiralTexture>(SpiralTexture::FromJson(json));
  if (type == CameraFieldRayset::kType)
    return std::make_unique<CameraFieldRayset>(CameraFieldRayset::FromJson(json));
  throw InputError(fmt::format(
      "unknown rayset type '{}' (known: {}, {}, {}, {}, {}, {}, {}, {}, {}, {})", type,
      PerspectiveImage::kType, ParallelImage::kType, ObjectImage::kType, CylindricalPanorama::kType,
      StripImage::kType, LightSlab::kType, ConcentricMosaic::kType, OccmRayset::kType,
      SpiralTexture::kType, CameraFieldRayset::kType));
}

}  // namespace

std::unique_ptr<Rayset> FromJson(const nlohmann::json& json) {
  try {
    return FromCheckedJson(json);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("ill-typed rayset description: {}", e.what()));
  }
}

}  // namespace rayset::raysets
