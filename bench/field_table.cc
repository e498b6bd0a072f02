// Every camera-field method on several fields with held-out views (docs/camera_field.md,
// scripts/povray_bench.sh): one row per field with each method's mean PSNR over the views that
// have data, the margins of combined over the plane sweep and over linear, the worst view, and
// how many views have more than 1 % of no data (left out of the means) and the most no data in
// one; the worst view of each field (by combined's PSNR, and by its margin over the sweep) is
// saved side by side with every method.
//   field_table OUT_DIR NAME FIELD.json CAMS.json [NAME FIELD.json CAMS.json ...]
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "rayset/core/io/image_io.h"
#include "rayset/render/field_eval.h"

using namespace rayset;
using namespace rayset::render;

namespace {

int Index(const FieldEvaluation& evaluation, FieldMethod method) {
  for (std::size_t i = 0; i < evaluation.mean.size(); ++i)
    if (evaluation.mean[i].method == method) return int(i);
  return -1;
}

struct Row {
  std::string name;
  std::vector<double> psnr;  // per method, AllFieldMethods() order
  double over_sweep = 0, over_linear = 0;
  double worst = 1e9, worst_over_sweep = 1e9, holes = 0, no_data = 0;
  int views = 0, views_without_data = 0;
};

// A view counts in the means when no method leaves more than this share of it without data.
constexpr double kMostNoData = 0.01;

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 5 || (argc - 2) % 3 != 0) {
    std::fprintf(stderr, "usage: field_table OUT_DIR NAME FIELD.json CAMS.json [...]\n");
    return 2;
  }
  const std::string out_dir = argv[1];
  const std::vector<FieldMethod> methods = AllFieldMethods();
  std::vector<Row> rows;
  for (int a = 2; a + 2 < argc; a += 3) {
    const std::string name = argv[a];
    const CameraField field = LoadCameraField(argv[a + 1]);
    const std::vector<HeldOutView> views = LoadHeldOutViews(argv[a + 2], field);
    const FieldEvaluation evaluation = EvaluateCameraField(field, views);
    const int linear = Index(evaluation, FieldMethod::kLinear);
    const int sweep = Index(evaluation, FieldMethod::kSweep);
    const int combined = Index(evaluation, FieldMethod::kCombined);
    const int disparity = Index(evaluation, FieldMethod::kDisparitySearch);
    if (linear < 0 || sweep < 0 || combined < 0 || disparity < 0) {
      std::fprintf(stderr, "field_table: %s has no disparity maps (run `rayset mvs` first)\n",
                   name.c_str());
      return 2;
    }
    Row row{name, std::vector<double>(methods.size(), 0)};
    row.views = int(views.size());
    std::size_t worst = 0, worst_margin = 0;
    std::string per_view = fmt::format("{:<6}", "view");
    for (FieldMethod method : methods) per_view += fmt::format(" {:>9}", ToString(method));
    per_view += "  no data\n";
    int counted = 0;
    for (std::size_t v = 0; v < views.size(); ++v) {
      const std::vector<MethodScore>& scores = evaluation.per_view[v];
      double no_data = 0;
      per_view += fmt::format("{:<6}", v);
      for (FieldMethod method : methods) {
        const MethodScore& s = scores[std::size_t(Index(evaluation, method))];
        per_view += fmt::format(" {:>9.2f}", s.psnr_db);
        no_data = std::max(no_data, s.no_data_fraction);
      }
      per_view += fmt::format("  {:.2f}%\n", 100 * no_data);
      row.no_data = std::max(row.no_data, no_data);
      if (no_data > kMostNoData) {
        ++row.views_without_data;
        continue;
      }
      ++counted;
      for (std::size_t m = 0; m < methods.size(); ++m)
        row.psnr[m] += scores[std::size_t(Index(evaluation, methods[m]))].psnr_db;
      row.holes += scores[std::size_t(disparity)].hole_fraction;
      const double c = scores[std::size_t(combined)].psnr_db;
      const double margin = c - scores[std::size_t(sweep)].psnr_db;
      if (c < row.worst) row.worst = c, worst = v;
      if (margin < row.worst_over_sweep) row.worst_over_sweep = margin, worst_margin = v;
    }
    for (double& psnr : row.psnr) psnr /= std::max(1, counted);
    row.holes /= std::max(1, counted);
    const auto at = [&](FieldMethod method) {
      return row
          .psnr[std::size_t(std::find(methods.begin(), methods.end(), method) - methods.begin())];
    };
    row.over_sweep = at(FieldMethod::kCombined) - at(FieldMethod::kSweep);
    row.over_linear = at(FieldMethod::kCombined) - at(FieldMethod::kLinear);
    std::printf("%s: %zu held-out views\n%s", name.c_str(), views.size(), per_view.c_str());
    for (auto [view, what] :
         {std::pair{worst, "worst"}, std::pair{worst_margin, "worst_vs_sweep"}}) {
      std::vector<ImageU8> images = {views[view].truth};
      for (const ImageU8& image : evaluation.images[view]) images.push_back(image);
      WriteImage(fmt::format("{}/{}_{}_view{:02d}.png", out_dir, name, what, view),
                 SideBySide(images));
    }
    rows.push_back(std::move(row));
  }
  std::string header = fmt::format("{:<14}", "field");
  for (FieldMethod method : methods) header += fmt::format(" {:>9}", ToString(method));
  header += fmt::format(" {:>8} {:>8} {:>8} {:>10} {:>7} {:>8} {:>7}\n", "c-sweep", "c-linear",
                        "worst c", "worst c-sw", "holes", "no data", "most");
  auto format_row = [&](const Row& row) {
    std::string line = fmt::format("{:<14}", row.name);
    for (double psnr : row.psnr) line += fmt::format(" {:>9.2f}", psnr);
    return line +
           fmt::format(" {:>+8.2f} {:>+8.2f} {:>8.2f} {:>+10.2f} {:>6.2f}% {:>8} {:>6.2f}%\n",
                       row.over_sweep, row.over_linear, row.worst, row.worst_over_sweep,
                       100 * row.holes, fmt::format("{}/{}", row.views_without_data, row.views),
                       100 * row.no_data);
  };
  std::string table = header;
  Row mean{"mean", std::vector<double>(methods.size(), 0)};
  const double n = double(rows.size());
  for (const Row& row : rows) {
    table += format_row(row);
    for (std::size_t m = 0; m < methods.size(); ++m) mean.psnr[m] += row.psnr[m] / n;
    mean.over_sweep += row.over_sweep / n;
    mean.over_linear += row.over_linear / n;
    mean.worst = std::min(mean.worst, row.worst);
    mean.worst_over_sweep = std::min(mean.worst_over_sweep, row.worst_over_sweep);
    mean.holes += row.holes / n;
    mean.views += row.views;
    mean.views_without_data += row.views_without_data;
    mean.no_data = std::max(mean.no_data, row.no_data);
  }
  table += format_row(mean);
  std::printf(
      "\nPSNR dB: the mean over each field's views with data (no method leaves more than 1 %% "
      "of the view without data); c-sweep, c-linear: combined's margins; worst c: combined's "
      "lowest view; worst c-sw: the view where combined gains least over the sweep; holes: "
      "disparity searching's mean share; no data: views with more than 1 %% no data (left out); "
      "most: the most no data in one view, any method. The last row: means over the fields, "
      "the worst, the sums and the most.\n%s",
      table.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "field_table: %s\n", e.what());
  return 1;
}
