#include "rayset/scene/texture.h"

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

TexturePoint At(double x, double y, double z) { return {Vec3(x, y, z), Vec2::Zero()}; }

TEST(TextureTest, CheckerAlternatesBetweenCells) {
  const Vec3 black = Vec3::Zero(), white = Vec3::Ones();
  const Texture checker = Texture::Checker(black, white, 0.5);
  EXPECT_EQ(checker.Evaluate(At(0.1, 0.1, 0)), black);
  EXPECT_EQ(checker.Evaluate(At(0.6, 0.1, 0)), white);
  EXPECT_EQ(checker.Evaluate(At(0.6, 0.6, 0)), black);
  EXPECT_EQ(checker.Evaluate(At(-0.1, 0.1, 0)), white);
}

TEST(TextureTest, StripesRunAcrossTheirAxis) {
  const Texture stripes = Texture::Stripes(Vec3::Zero(), Vec3::Ones(), 1.0, Vec3::UnitY());
  EXPECT_EQ(stripes.Evaluate(At(5, 0.25, 0)), Vec3::Zero());
  EXPECT_EQ(stripes.Evaluate(At(-5, 0.75, 3)), Vec3::Ones());
}

TEST(TextureTest, NoiseStaysBetweenItsColoursAndIsDeterministic) {
  const Vec3 a(0.1, 0.2, 0.3), b(0.9, 0.8, 0.7);
  const Texture noise = Texture::Noise(a, b, 0.3, 4);
  double lowest = 1, highest = 0;
  for (int i = 0; i < 200; ++i) {
    const TexturePoint p = At(0.037 * i, -0.011 * i, 0.5);
    const Vec3 c = noise.Evaluate(p);
    EXPECT_EQ(c, noise.Evaluate(p));
    const double t = (c.x() - a.x()) / (b.x() - a.x());
    EXPECT_GE(t, 0);
    EXPECT_LE(t, 1);
    lowest = std::min(lowest, t), highest = std::max(highest, t);
  }
  EXPECT_GT(highest - lowest, 0.2) << "noise should vary";
}

TEST(TextureTest, ImageIsLookedUpByUvWithVUp) {
  ImageF image(2, 2, 3, 0.f);
  image.at(0, 0, 0) = 1.f;  // top-left red
  image.at(1, 1, 2) = 1.f;  // bottom-right blue
  const Texture texture = Texture::Image(image);
  EXPECT_NEAR(texture.Evaluate({Vec3::Zero(), Vec2(0.1, 0.9)}).x(), 1.0, 1e-6);
  EXPECT_NEAR(texture.Evaluate({Vec3::Zero(), Vec2(0.9, 0.1)}).z(), 1.0, 1e-6);
}

TEST(TextureTest, FactoriesRejectBadValues) {
  EXPECT_THROW(Texture::Constant(Vec3(1.5, 0, 0)), InputError);
  EXPECT_THROW(Texture::Checker(Vec3::Zero(), Vec3::Ones(), 0), InputError);
  EXPECT_THROW(Texture::Noise(Vec3::Zero(), Vec3::Ones(), 1, 0), InputError);
  EXPECT_THROW(Texture::Image(ImageF(2, 2, 1)), InputError);
}

}  // namespace
}  // namespace rayset::scene
