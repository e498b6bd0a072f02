#include "rayset/edit/filter_spec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/ranges.h>

#include "rayset/core/error.h"
#include "rayset/edit/image_warp.h"
#include "rayset/edit/light_slab_filters.h"
#include "rayset/edit/local_reshading.h"

namespace rayset::edit {
namespace {

using Keys = std::vector<std::string>;

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

// A filter spec's parameters, read with type checks and messages that quote the spec.
class SpecReader {
 public:
  explicit SpecReader(const FilterSpec& spec) : spec_(spec) {}

  bool Has(const std::string& key) const { return Find(key) != nullptr; }

  std::vector<double> Numbers(const std::string& key) const {
    const std::string* text = Find(key);
    std::vector<double> values;
    std::istringstream words(*text);
    std::string word;
    while (words >> word) {
      double value = 0;
      const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
      CheckInput(error == std::errc() && end == word.data() + word.size() && std::isfinite(value),
                 "filter '{}': {}='{}' is not a number", spec_.text, key, *text);
      values.push_back(value);
    }
    return values;
  }

  std::vector<double> Numbers(const std::string& key, std::size_t count) const {
    const std::vector<double> values = Numbers(key);
    CheckInput(values.size() == count, "filter '{}': {} needs {} numbers, it has {}", spec_.text,
               key, count, values.size());
    return values;
  }

  double Number(const std::string& key, double fallback) const {
    return Has(key) ? Numbers(key, 1)[0] : fallback;
  }

  Vec3 Vector(const std::string& key, const Vec3& fallback) const {
    if (!Has(key)) return fallback;
    const std::vector<double> v = Numbers(key, 3);
    return {v[0], v[1], v[2]};
  }

  void Require(const std::string& key) const {
    CheckInput(Has(key), "filter '{}' needs the parameter '{}'", spec_.text, key);
  }

 private:
  const std::string* Find(const std::string& key) const {
    for (const auto& [k, v] : spec_.params)
      if (k == key) return &v;
    return nullptr;
  }

  const FilterSpec& spec_;
};

void CheckKeys(const FilterSpec& spec, const Keys& known) {
  for (const auto& [key, value] : spec.params)
    CheckInput(std::find(known.begin(), known.end(), key) != known.end(),
               "filter '{}' has no parameter '{}' (it takes: {})", spec.name, key,
               fmt::join(known, ", "));
}

const Keys* FindKeys(const std::vector<std::pair<std::string, Keys>>& table,
                     const std::string& name) {
  for (const auto& [n, keys] : table)
    if (n == name) return &keys;
  return nullptr;
}

const std::vector<std::pair<std::string, Keys>>& DistortionTable() {
  static const std::vector<std::pair<std::string, Keys>> table = {
      {"random", {"k", "seed"}},
      {"wide-angle", {"k"}},
      {"ripple-h", {"k", "lambda"}},
      {"ripple-v", {"k", "lambda"}},
      {"ripple-circular", {"k", "lambda"}},
      {"warp", {"grid", "dx", "dy"}}};
  return table;
}

// Region filters take the lattice's axis names as keys besides these.
const std::vector<std::pair<std::string, Keys>>& ReshadingTable() {
  static const std::vector<std::pair<std::string, Keys>> table = {
      {"gamma", {"gamma"}},
      {"brightness-contrast", {"brightness", "contrast"}},
      {"color-matrix", {"m"}},
      {"lut", {"values"}},
      {"paint", {"color", "opacity"}},
      {"cut", {"background"}},
      {"relight", {"position", "color", "ambient"}}};
  return table;
}

std::vector<std::string> Names(const std::vector<std::pair<std::string, Keys>>& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.push_back(entry.first);
  return names;
}

// The extent of a lattice axis, and the middle of its samples.
double Span(const LatticeAxis& axis) {
  return axis.count > 1 ? (axis.count - 1) * std::abs(axis.step) : std::abs(axis.step);
}
double Middle(const LatticeAxis& axis) { return axis.first + 0.5 * (axis.count - 1) * axis.step; }

double MeanStep(const Lattice& lattice) {
  double sum = 0;
  for (const LatticeAxis& axis : lattice.axes()) sum += std::abs(axis.step);
  return sum / lattice.dimension();
}

// A region from keys named after the lattice's axes ("s=LO HI").
ParamRegion RegionFrom(const FilterSpec& spec, const SpecReader& reader, const Lattice& lattice,
                       const Keys& other_keys) {
  Keys known = other_keys;
  for (const LatticeAxis& axis : lattice.axes()) known.push_back(axis.name);
  CheckKeys(spec, known);
  ParamRegion region = ParamRegion::Everything(lattice.dimension());
  for (int i = 0; i < lattice.dimension(); ++i) {
    const std::string& axis = lattice.axis(i).name;
    if (!reader.Has(axis)) continue;
    const std::vector<double> bounds = reader.Numbers(axis, 2);
    CheckInput(bounds[0] <= bounds[1], "filter '{}': {} runs from {} to {}", spec.text, axis,
               bounds[0], bounds[1]);
    region.lo[i] = bounds[0];
    region.hi[i] = bounds[1];
  }
  return region;
}

// Eq. 3-12's velocity field F sampled on a grid of nx × ny nodes spanning the lattice (corner
// nodes on the corner samples), dx and dy row by row; bilinear between the nodes.
ImageWarpFilter WarpFromSpec(const FilterSpec& spec, const SpecReader& reader,
                             const Lattice& lattice) {
  for (const char* key : {"grid", "dx", "dy"}) reader.Require(key);
  const std::vector<double> grid = reader.Numbers("grid", 2);
  const bool whole = grid[0] == std::floor(grid[0]) && grid[1] == std::floor(grid[1]);
  CheckInput(whole && grid[0] >= 2 && grid[1] >= 2 && grid[0] * grid[1] <= 1e6,
             "filter '{}': grid must be two whole numbers >= 2", spec.text);
  const int nx = int(grid[0]), ny = int(grid[1]);
  const std::vector<double> dx = reader.Numbers("dx", std::size_t(nx) * ny);
  const std::vector<double> dy = reader.Numbers("dy", std::size_t(nx) * ny);
  ImageF field(nx, ny, 2);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      field.at(i, j, 0) = float(dx[std::size_t(j) * nx + i]);
      field.at(i, j, 1) = float(dy[std::size_t(j) * nx + i]);
    }
  const auto node_axis = [](const LatticeAxis& axis, int nodes) {
    return LatticeAxis{axis.name, nodes, axis.first,
                       Span(axis) / (nodes - 1) * (axis.step < 0 ? -1 : 1)};
  };
  return ImageWarpFilter::FromSampledField(field, node_axis(lattice.axis(0), nx),
                                           node_axis(lattice.axis(1), ny));
}

}  // namespace

FilterSpec ParseFilterSpec(const std::string& text) {
  FilterSpec spec;
  spec.text = text;
  const std::size_t colon = text.find(':');
  spec.name = Trim(text.substr(0, colon));
  CheckInput(!spec.name.empty(), "filter '{}' has no name (expected NAME[:key=value,...])", text);
  if (colon == std::string::npos) return spec;
  std::istringstream items(text.substr(colon + 1));
  std::string item;
  while (std::getline(items, item, ',')) {
    const std::size_t equals = item.find('=');
    CheckInput(equals != std::string::npos, "filter '{}': '{}' is not key=value", text, item);
    const std::string key = Trim(item.substr(0, equals));
    const std::string value = Trim(item.substr(equals + 1));
    CheckInput(!key.empty() && !value.empty(), "filter '{}': '{}' is not key=value", text, item);
    for (const auto& param : spec.params)
      CheckInput(param.first != key, "filter '{}' gives '{}' twice", text, key);
    spec.params.emplace_back(key, value);
  }
  CheckInput(!spec.params.empty(), "filter '{}' has a ':' but no parameters", text);
  return spec;
}

const std::vector<std::string>& DistortionFilterNames() {
  static const std::vector<std::string> names = Names(DistortionTable());
  return names;
}

void CheckDistortionFilterSpec(const FilterSpec& spec) {
  const Keys* keys = FindKeys(DistortionTable(), spec.name);
  CheckInput(keys != nullptr, "unknown distortion filter '{}' (known: {})", spec.name,
             fmt::join(DistortionFilterNames(), ", "));
  CheckKeys(spec, *keys);
}

DistortionFilterPtr MakeDistortionFilter(const FilterSpec& spec, const Lattice& lattice) {
  CheckDistortionFilterSpec(spec);
  const SpecReader reader(spec);
  const int dimension = lattice.dimension();
  const bool slab = dimension == 4;
  const std::string& name = spec.name;

  if (name == "random") {
    const double seed = reader.Number("seed", 1);
    CheckInput(seed >= 0 && seed == std::floor(seed) && seed < 0x1p53,
               "filter '{}': seed must be a whole number >= 0", spec.text);
    return std::make_shared<RandomFilter>(reader.Number("k", 2 * MeanStep(lattice)),
                                          std::uint64_t(seed));
  }
  if (name == "warp") {
    CheckInput(dimension == 2, "filter 'warp' does not apply to a {}D rayset (it warps an image)",
               dimension);
    return std::make_shared<ImageWarpFilter>(WarpFromSpec(spec, reader, lattice));
  }
  // A 3D rayset's axes are (r, α, v) (concentric mosaics): its columns ripple in α by the
  // height v; a circle in (α, v) would mix radians with pixels.
  const bool mosaic = dimension == 3 && name == "ripple-h";
  CheckInput(slab || mosaic || (dimension == 2 && name != "wide-angle" && name != "ripple-v"),
             "filter '{}' does not apply to a {}D rayset ({})", name, dimension,
             name == "wide-angle" || name == "ripple-v" ? "it needs a light slab's camera plane"
             : name == "ripple-h" ? "it needs a light slab, concentric mosaics or a 2D rayset"
                                  : "it needs a light slab or a 2D rayset");
  // The image-plane axes: (s, t) of a slab, (α, v) of concentric mosaics, the two axes of a
  // 2D rayset.
  const int a = slab ? kSlabS : mosaic ? 1 : 0, b = slab ? kSlabT : mosaic ? 2 : 1;
  const LatticeAxis &axis_a = lattice.axis(a), &axis_b = lattice.axis(b);
  if (name == "wide-angle")
    return std::make_shared<WideObjectAngleFilter>(
        reader.Number("k", 0.75 * Span(lattice.axis(kSlabU)) / Span(axis_a)));
  if (name == "ripple-h")
    return std::make_shared<RippleFilter>(
        name, reader.Number("k", Span(axis_a) / 64),
        reader.Number("lambda", Span(axis_b) / (12 * std::numbers::pi)), a, b);
  if (name == "ripple-v")
    return std::make_shared<RippleFilter>(
        name, reader.Number("k", Span(lattice.axis(kSlabV)) / 4),
        reader.Number("lambda", Span(axis_b) / (12 * std::numbers::pi)), kSlabV, b);
  // ripple-circular
  return std::make_shared<CircularRippleFilter>(
      reader.Number("k", Span(axis_a) / 100),
      reader.Number("lambda", Span(axis_a) / (16 * std::numbers::pi)), Middle(axis_a),
      Middle(axis_b), a, b);
}

const std::vector<std::string>& ReshadingFilterNames() {
  static const std::vector<std::string> names = Names(ReshadingTable());
  return names;
}

void CheckReshadingFilterSpec(const FilterSpec& spec) {
  const Keys* keys = FindKeys(ReshadingTable(), spec.name);
  CheckInput(keys != nullptr, "unknown re-shading filter '{}' (known: {})", spec.name,
             fmt::join(ReshadingFilterNames(), ", "));
  // The region filters also take axis names, which only the lattice knows.
  if (spec.name != "paint" && spec.name != "cut") CheckKeys(spec, *keys);
}

ReshadingFilterPtr MakeReshadingFilter(const FilterSpec& spec, const Lattice& lattice) {
  CheckReshadingFilterSpec(spec);
  const SpecReader reader(spec);
  const std::string& name = spec.name;
  if (name == "gamma") return std::make_shared<GammaFilter>(reader.Number("gamma", 2.2));
  if (name == "brightness-contrast")
    return std::make_shared<BrightnessContrastFilter>(reader.Number("brightness", 0),
                                                      reader.Number("contrast", 1));
  if (name == "color-matrix") {
    reader.Require("m");
    const std::vector<double> m = reader.Numbers("m", 9);
    Mat3 matrix;
    matrix << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
    return std::make_shared<ColorMatrixFilter>(matrix);
  }
  if (name == "lut") {
    reader.Require("values");
    const std::vector<double> values = reader.Numbers("values");
    return std::make_shared<LookupTableFilter>(std::vector<float>(values.begin(), values.end()));
  }
  if (name == "paint")
    return std::make_shared<PaintFilter>(RegionFrom(spec, reader, lattice, {"color", "opacity"}),
                                         reader.Vector("color", Vec3(1, 0, 0)),
                                         reader.Number("opacity", 0.5));
  if (name == "cut")
    return std::make_shared<CutOutFilter>(RegionFrom(spec, reader, lattice, {"background"}),
                                          reader.Vector("background", Vec3::Zero()));
  // relight
  reader.Require("position");
  RelightOptions options;
  options.position = reader.Vector("position", Vec3::Zero());
  options.light_rgb = reader.Vector("color", options.light_rgb);
  options.ambient = reader.Number("ambient", options.ambient);
  return std::make_shared<RelightFilter>(options);
}

}  // namespace rayset::edit
