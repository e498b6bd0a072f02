#include "rayset/morph/morph_regions.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"

namespace rayset::morph {
namespace {

using nlohmann::json;

json GoodRegions() {
  return json::parse(R"({"layers": [
    {"name": "box", "regions": [
      {"name": "front", "priority": 3,
       "a": [[10, 10], [30, 10], [30, 30], [10, 30]],
       "b": [[20, 10], [40, 10], [40, 30], [20, 30]],
       "holes": [{"a": [[15, 15], [20, 15], [20, 20]], "b": [[25, 15], [30, 15], [30, 20]]}],
       "features": [{"a": [[12, 25], [28, 25]], "b": [[22, 25], [38, 25]]}]}]},
    {"name": "background", "fill_from_both": false}],
   "regions": [{"layer": "background", "name": "sky", "priority": 1,
                "a": [[-10, -10], [110, -10], [110, 90], [-10, 90]],
                "b": [[-12, -10], [108, -10], [108, 90], [-12, 90]]}]})");
}

// The message of the InputError that parsing `j` throws ("" if none).
std::string ParseError(const json& j) {
  try {
    ParseMorphRegions(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MorphRegionsTest, ParsesLayersHolesFeaturesAndTopLevelRegions) {
  const MorphRegions regions = ParseMorphRegions(GoodRegions());
  ASSERT_EQ(regions.layers.size(), 2u);
  EXPECT_EQ(regions.NumRegions(), 2);
  const MorphRegion& front = regions.layers[0].regions[0];
  EXPECT_EQ(front.priority, 3);
  ASSERT_EQ(front.a.holes.size(), 1u);
  ASSERT_EQ(front.features_b.size(), 1u);
  EXPECT_EQ(front.features_b[0].q, Point2(38, 25));
  EXPECT_EQ(regions.layers[1].regions[0].name, "sky");
  EXPECT_FALSE(regions.FillsFromBoth(1));  // explicit false on the bottom layer
  EXPECT_FALSE(regions.FillsFromBoth(0));
}

TEST(MorphRegionsTest, JsonRoundTrip) {
  const MorphRegions regions = ParseMorphRegions(GoodRegions());
  const MorphRegions back = ParseMorphRegions(MorphRegionsToJson(regions));
  ASSERT_EQ(back.NumRegions(), 2);
  EXPECT_EQ(back.layers[0].regions[0].b.holes[0], regions.layers[0].regions[0].b.holes[0]);
  EXPECT_EQ(back.layers[0].regions[0].features_a[0].q, Point2(28, 25));
  EXPECT_EQ(back.layers[1].regions[0].b.outline, regions.layers[1].regions[0].b.outline);
  EXPECT_EQ(back.layers[1].fill_from_both, std::optional<bool>(false));
}

TEST(MorphRegionsTest, BottomLayerFillsFromBothByDefault) {
  json j = GoodRegions();
  j["layers"][1].erase("fill_from_both");
  EXPECT_TRUE(ParseMorphRegions(j).FillsFromBoth(1));
}

TEST(MorphRegionsTest, InterpolatesVerticesLinearly) {
  const MorphRegions regions = ParseMorphRegions(GoodRegions());
  const MorphRegion& front = regions.layers[0].regions[0];
  EXPECT_EQ(front.ShapeAt(0).outline, front.a.outline);
  EXPECT_EQ(front.ShapeAt(1).outline, front.b.outline);
  EXPECT_EQ(front.ShapeAt(0.5).outline[1], Point2(35, 10));
  EXPECT_EQ(front.ShapeAt(0.5).holes[0][2], Point2(25, 20));
  EXPECT_EQ(front.FeaturesAt(0.25)[0].p, Point2(14.5, 25));
}

TEST(MorphRegionsTest, InsideTestHonoursHoles) {
  const MorphRegions regions = ParseMorphRegions(GoodRegions());
  const MorphRegion& front = regions.layers[0].regions[0];
  EXPECT_TRUE(front.a.Contains(Point2(25, 25)));
  EXPECT_FALSE(front.a.Contains(Point2(19, 16)));  // in the triangular hole
  EXPECT_FALSE(front.a.Contains(Point2(5, 25)));
  EXPECT_EQ(front.a.BoundarySegments().size(), 7u);
}

TEST(MorphRegionsTest, SelfIntersectionTest) {
  EXPECT_FALSE(PolygonSelfIntersects({{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
  EXPECT_TRUE(PolygonSelfIntersects({{0, 0}, {4, 4}, {4, 0}, {0, 4}}));           // bow tie
  EXPECT_TRUE(PolygonSelfIntersects({{0, 0}, {4, 0}, {2, 0}}));                   // folds back
  EXPECT_TRUE(PolygonSelfIntersects({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}));   // touches
  EXPECT_FALSE(PolygonSelfIntersects({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}));  // concave
}

TEST(MorphRegionsTest, RejectsDifferentVertexCountsInAAndB) {
  json j = GoodRegions();
  j["layers"][0]["regions"][0]["b"].push_back({20, 40});
  EXPECT_EQ(ParseError(j),
            "layer 'box' region 'front' outline: 4 vertices in A but 5 in B (vertices correspond)");
  j = GoodRegions();
  j["layers"][0]["regions"][0]["holes"][0]["a"].push_back({16, 18});
  EXPECT_NE(ParseError(j).find("hole 0: 4 vertices in A but 3 in B"), std::string::npos);
}

TEST(MorphRegionsTest, RejectsSelfIntersectingOutlines) {
  json j = GoodRegions();
  j["layers"][0]["regions"][0]["b"] = json::array({{20, 10}, {40, 30}, {40, 10}, {20, 30}});
  EXPECT_EQ(ParseError(j),
            "layer 'box' region 'front' outline in B: the outline intersects itself");
}

TEST(MorphRegionsTest, RejectsUnknownLayerNames) {
  json j = GoodRegions();
  j["regions"][0]["layer"] = "sky";
  EXPECT_EQ(ParseError(j), "top-level region 0 names unknown layer 'sky'");
}

TEST(MorphRegionsTest, RejectsOtherMalformedRegions) {
  json j = GoodRegions();
  j.erase("regions");
  j["layers"][1]["name"] = "box";
  EXPECT_EQ(ParseError(j), "two layers are named 'box'");
  j = GoodRegions();
  j["layers"][0]["regions"][0]["holes"][0]["a"] = json::array({{50, 50}, {53, 50}, {53, 53}});
  EXPECT_NE(ParseError(j).find("hole 0 does not lie strictly inside"), std::string::npos);
  j = GoodRegions();
  j["layers"][0]["regions"][0]["features"][0]["a"].push_back({1, 1});
  EXPECT_NE(ParseError(j).find("a feature is a segment of 2 points"), std::string::npos);
  j = GoodRegions();
  j["layers"][0]["regions"][0]["a"][1] = {10, 10};
  EXPECT_NE(ParseError(j).find("coincide"), std::string::npos);
  j = GoodRegions();
  j["layers"][0]["regions"][0]["a"][1] = "x";
  EXPECT_NE(ParseError(j).find("a vertex must be [x, y]"), std::string::npos);
  j = GoodRegions();
  j["layers"][0]["regions"][0].erase("b");
  EXPECT_NE(ParseError(j).find("missing \"b\""), std::string::npos);
  EXPECT_NE(ParseError(json::parse(R"({"layers": []})")).find("non-empty"), std::string::npos);
}

TEST(MorphRegionsTest, ReadNamesTheFileAndRejectsMalformedJson) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "rayset_morph_regions_test.json").string();
  std::ofstream(path) << GoodRegions().dump();
  EXPECT_EQ(ReadMorphRegions(path).NumRegions(), 2);
  std::ofstream(path) << "{\"layers\": [";
  try {
    ReadMorphRegions(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": malformed JSON", 0), 0u) << e.what();
  }
  EXPECT_THROW(ReadMorphRegions(path + ".missing"), InputError);
}

}  // namespace
}  // namespace rayset::morph
