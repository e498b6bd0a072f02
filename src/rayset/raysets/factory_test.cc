#include "rayset/raysets/factory.h"

#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>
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
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<std::unique_ptr<Rayset>> OneOfEach() {
  const Lattice plane_lattice({{"u", 5, -1, 0.5}, {"v", 4, 0, 0.25}});
  const ParametricPlane plane{Vec3(0, 0, 1), Vec3(1, 0.1, 0), Vec3(0, 1, 0.2)};
  Intrinsics k;
  k.width = 8;
  k.height = 6;
  k.fx = k.fy = 10;
  k.cx = 4;
  k.cy = 3;
  std::vector<std::unique_ptr<Rayset>> all;
  all.push_back(std::make_unique<PerspectiveImage>(PerspectiveImage::FromCamera(
      PinholeCamera(k, LookAt(Vec3(1, 2, 3), Vec3::Zero(), Vec3::UnitZ())))));
  all.push_back(std::make_unique<ParallelImage>(plane, 0.4, -0.9, plane_lattice));
  all.push_back(std::make_unique<ObjectImage>(plane, Vec3(0.1, 0.2, -2), plane_lattice));
  all.push_back(std::make_unique<CylindricalPanorama>(
      Vec3(1, 0, 0), 2.5, Lattice({{"u", 12, 0, 2 * kPi / 12, true}, {"v", 3, 1, -1}})));
  all.push_back(std::make_unique<StripImage>(
      std::make_shared<LinearStripPath>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()),
      plane_lattice));
  all.push_back(std::make_unique<StripImage>(
      std::make_shared<CircularStripPath>(Vec3(0, 0, 1), 3, Vec3(-1, 0, 0), Vec3(0, 0, 1)),
      Lattice({{"u", 12, 0, 2 * kPi / 12, true}, {"v", 3, -1, 1}})));
  all.push_back(std::make_unique<LightSlab>(
      plane, ParametricPlane{Vec3(0, 0, 3), Vec3::UnitX(), Vec3::UnitY()},
      Lattice({{"u", 2, 0, 1}, {"v", 2, 0, 1}, {"s", 3, 0, 1}, {"t", 3, 0, 1}})));
  all.push_back(std::make_unique<ConcentricMosaic>(
      Vec3(0, 0, 1), 1.5,
      Lattice({{"r", 3, 0, 0.5}, {"alpha", 8, 0, 2 * kPi / 8, true}, {"v", 3, -1, 1}})));
  return all;
}

TEST(FactoryTest, RebuildsEveryRepresentationFromItsJson) {
  std::mt19937 rng(9);
  for (const std::unique_ptr<Rayset>& original : OneOfEach()) {
    // Through text, as in a file.
    const nlohmann::json json = nlohmann::json::parse(original->ToJson().dump());
    const std::unique_ptr<Rayset> rebuilt = FromJson(json);
    ASSERT_NE(rebuilt, nullptr);
    EXPECT_EQ(rebuilt->type(), original->type());
    EXPECT_EQ(rebuilt->ToJson(), original->ToJson()) << original->type();
    EXPECT_EQ(rebuilt->lattice().size(), original->lattice().size());
    for (int n = 0; n < 20; ++n) {
      const Params u = testing::RandomParams(original->lattice(), &rng);
      testing::ExpectSameRay(original->Support(u), rebuilt->Support(u), 0);
    }
  }
}

// The raysets of chapters 4 and 6 round-trip their own JSON in their tests; here, that the
// factory dispatches to them.
TEST(FactoryTest, DispatchesToTheOtherRaysetsOfTheFolder) {
  Intrinsics k;
  k.width = 8;
  k.height = 6;
  k.fx = k.fy = 10;
  k.cx = 4;
  k.cy = 3;
  std::vector<std::unique_ptr<Rayset>> all;
  all.push_back(std::make_unique<CameraFieldRayset>(
      std::make_shared<PlanarSurface>(Vec3::Zero(), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0),
                                      Mat3::Identity()),
      3, 2, k));
  all.push_back(std::make_unique<SpiralTexture>(
      ParametricPlane{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()}, 8, 8, 0.2));
  all.push_back(std::make_unique<OccmRayset>(OccmCylinder{}, OccmSize{4, 8, 3}));
  std::mt19937 rng(4);
  for (const std::unique_ptr<Rayset>& original : all) {
    const std::unique_ptr<Rayset> rebuilt = FromJson(original->ToJson());
    EXPECT_EQ(rebuilt->type(), original->type());
    EXPECT_EQ(rebuilt->lattice().size(), original->lattice().size());
    for (int n = 0; n < 20; ++n) {
      const Params u = testing::RandomParams(original->lattice(), &rng);
      testing::ExpectSameRay(original->Support(u), rebuilt->Support(u), 1e-9);
    }
  }
}

TEST(FactoryTest, UnknownTypesAndBadFieldsAreInputErrors) {
  EXPECT_THROW(FromJson(nlohmann::json::parse(R"({"type": "hologram"})")), InputError);
  EXPECT_THROW(FromJson(nlohmann::json::parse("[1, 2]")), InputError);
  nlohmann::json json = OneOfEach()[0]->ToJson();
  json.erase("center");
  EXPECT_THROW(FromJson(json), InputError);
  json = OneOfEach()[0]->ToJson();
  json["center"] = "here";
  EXPECT_THROW(FromJson(json), InputError);
  json = OneOfEach()[7]->ToJson();
  json["lattice"]["axes"][0]["count"] = 0;
  EXPECT_THROW(FromJson(json), InputError);
  json["lattice"]["axes"][0]["count"] = 1e6;  // not an integer in JSON terms
  EXPECT_THROW(FromJson(json), InputError);
  json = OneOfEach()[7]->ToJson();
  for (auto& axis : json["lattice"]["axes"]) axis["count"] = 1 << 20;
  EXPECT_THROW(FromJson(json), InputError);  // 2^60 samples
  json = OneOfEach()[4]->ToJson();
  json["path"]["kind"] = "spiral";
  EXPECT_THROW(FromJson(json), InputError);
}

}  // namespace
}  // namespace rayset::raysets
