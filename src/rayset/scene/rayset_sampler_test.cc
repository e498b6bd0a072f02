#include "rayset/scene/rayset_sampler.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/parallel.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/default_scene.h"

namespace rayset::scene {
namespace {

// A minimal rayset for the test: the pixel-centre rays of a pinhole camera, U = (x, y).
class PinholeRayset : public Rayset {
 public:
  explicit PinholeRayset(const PinholeCamera& camera)
      : camera_(camera),
        lattice_(
            {{"x", camera.width(), 0.5, 1.0, false}, {"y", camera.height(), 0.5, 1.0, false}}) {}
  std::string type() const override { return "test_pinhole"; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override { return camera_.PixelRay(u[0], u[1]); }
  std::optional<Params> Reverse(const Ray&) const override { return std::nullopt; }
  bool has_reverse() const override { return false; }
  Taxonomy taxonomy() const override { return {}; }
  nlohmann::json ToJson() const override { return {}; }

 private:
  PinholeCamera camera_;
  Lattice lattice_;
};

PinholeCamera TestCamera() {
  Intrinsics intrinsics;
  intrinsics.width = 48;
  intrinsics.height = 36;
  intrinsics.fx = intrinsics.fy = 40;
  intrinsics.cx = 24;
  intrinsics.cy = 18;
  return PinholeCamera(intrinsics, LookAt(Vec3(0.1, -4, 0.8), Vec3(0.1, 0, 0.8), Vec3::UnitZ()));
}

TEST(RaysetSamplerTest, FillsTheFourChannelsAsTheCameraRenderDoes) {
  DefaultSceneOptions options;
  options.include_bunny = false;
  const SceneSetup setup = MakeDefaultScene(options);
  const PinholeCamera camera = TestCamera();
  const PinholeRayset rayset(camera);
  const AttributeStore store = SampleRayset(setup.scene, rayset, {});
  ASSERT_EQ(store.num_samples(), 48 * 36);
  const RenderedView view = RenderPinhole(setup.scene, camera, {});
  const AttributeChannel& color = store.Get(channel::kColor);
  const AttributeChannel& depth = store.Get(channel::kDepth);
  const AttributeChannel& normal = store.Get(channel::kNormal);
  const AttributeChannel& id = store.Get(channel::kObjectId);
  for (int y = 0; y < 36; ++y) {
    for (int x = 0; x < 48; ++x) {
      const std::int64_t i = rayset.lattice().Flatten({x, y});
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(color.at(i)[c], view.color.at(x, y, c));
        ASSERT_EQ(normal.at(i)[c], view.normal.at(x, y, c));
      }
      ASSERT_EQ(int(id.at(i)[0]), view.object_id.at(x, y));
      // Distance along the ray times the cosine to the axis is the z-depth.
      const Ray ray = camera.PixelRay(x + 0.5, y + 0.5);
      EXPECT_NEAR(depth.at(i)[0] * ray.direction.dot(camera.forward()), view.depth_z.at(x, y),
                  1e-5 * view.depth_z.at(x, y));
    }
  }
}

TEST(RaysetSamplerTest, MissesHaveInfiniteDepthAndNoObject) {
  Scene scene;
  scene.AddSphere({Vec3(0, 10, 0), 0.1}, Material{}, "speck");
  scene.Commit();
  const AttributeStore store = SampleRayset(scene, PinholeRayset(TestCamera()), {});
  EXPECT_TRUE(std::isinf(store.Get(channel::kDepth).at(0)[0]));
  EXPECT_EQ(store.Get(channel::kObjectId).at(0)[0], -1.f);
}

TEST(RaysetSamplerTest, DeterministicForAnyThreadCount) {
  DefaultSceneOptions options;
  options.include_bunny = false;
  const SceneSetup setup = MakeDefaultScene(options);
  const PinholeRayset rayset(TestCamera());
  SetNumThreads(1);
  const AttributeStore one = SampleRayset(setup.scene, rayset, {});
  SetNumThreads(2);
  const AttributeStore two = SampleRayset(setup.scene, rayset, {});
  SetNumThreads(0);
  EXPECT_EQ(one.Get(channel::kColor).values, two.Get(channel::kColor).values);
  EXPECT_EQ(one.Get(channel::kDepth).values, two.Get(channel::kDepth).values);
}

}  // namespace
}  // namespace rayset::scene
