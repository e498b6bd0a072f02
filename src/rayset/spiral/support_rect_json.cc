#include "rayset/spiral/support_rect_json.h"

#include <array>
#include <fstream>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"

namespace rayset::spiral {
namespace {

Vec3 ReadCorner(const nlohmann::json& node, const std::string& where) {
  CheckInput(node.is_array() && node.size() == 3 && node[0].is_number() && node[1].is_number() &&
                 node[2].is_number(),
             "{}: a corner must be [x, y, z]", where);
  return {node[0].get<double>(), node[1].get<double>(), node[2].get<double>()};
}

}  // namespace

std::vector<SupportRect> ReadSupportRects(const std::string& path) {
  std::ifstream file(path);
  CheckInput(file.good(), "{}: cannot open the support rectangles", path);
  nlohmann::json json;
  try {
    file >> json;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed JSON: {}", path, e.what()));
  }
  CheckInput(json.is_object() && json.contains("rectangles") && json["rectangles"].is_array() &&
                 !json["rectangles"].empty(),
             "{}: expected {{\"rectangles\": [...]}} with at least one rectangle", path);
  std::vector<SupportRect> rects;
  for (std::size_t r = 0; r < json["rectangles"].size(); ++r) {
    const nlohmann::json& node = json["rectangles"][r];
    const std::string where = fmt::format("{}: rectangle {}", path, r);
    CheckInput(node.is_object() && node.contains("corners") && node["corners"].is_array() &&
                   node["corners"].size() == 4,
               "{}: needs \"corners\": four [x, y, z]", where);
    std::array<Vec3, 4> p;
    for (int c = 0; c < 4; ++c) p[c] = ReadCorner(node["corners"][c], where);
    SupportRect rect;
    rect.rectangle = {p[0], p[1] - p[0], p[3] - p[0]};
    rect.rectangle.Check(where);
    const double size = std::max(rect.rectangle.a_axis.norm(), rect.rectangle.b_axis.norm());
    CheckInput(
        (p[2] - (p[1] + p[3] - p[0])).norm() <= 1e-6 * size &&
            std::abs(rect.rectangle.a_axis.normalized().dot(rect.rectangle.b_axis.normalized())) <=
                1e-6,
        "{}: corners are not a rectangle (p2 must be p1 + p3 - p0, edges perpendicular)", where);
    CheckInput(node.contains("resolution") && node["resolution"].is_array() &&
                   node["resolution"].size() == 2 && node["resolution"][0].is_number_integer() &&
                   node["resolution"][1].is_number_integer(),
               "{}: needs \"resolution\": [M, N] in pixels", where);
    if (node.contains("centre_of_projection"))
      rect.centre_of_projection = ReadCorner(node["centre_of_projection"], where);
    rect.width_px = node["resolution"][0].get<int>();
    rect.height_px = node["resolution"][1].get<int>();
    CheckInput(
        rect.width_px > 0 && rect.height_px > 0 && rect.width_px <= 8192 && rect.height_px <= 8192,
        "{}: resolution {}x{} must lie in [1, 8192]", where, rect.width_px, rect.height_px);
    rects.push_back(rect);
  }
  return rects;
}

}  // namespace rayset::spiral
