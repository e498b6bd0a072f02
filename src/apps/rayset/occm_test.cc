// Command-line tests of `rayset occm build` and `rayset occm render`, good and bad input.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "apps/rayset/cli_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/raysets/occm_file.h"
#include "rayset/scene/default_scene.h"
#include "rayset/scene/triangle_mesh.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kBunny = scene::kOpenCvDocBunnyPath;

// An ASCII PLY of `mesh`.
void WritePly(const std::string& path, const scene::TriangleMesh& mesh) {
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
      << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : mesh.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const Eigen::Vector3i& t : mesh.triangles)
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

// A closed bumpy sphere of radius about 1 about the origin: one vertex at each pole, rings of
// `segments` vertices between them.
scene::TriangleMesh ClosedBall(int rings, int segments) {
  scene::TriangleMesh mesh;
  const double pi = 3.14159265358979323846;
  mesh.vertices.emplace_back(0, 1, 0);
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const double theta = pi * i / rings, phi = 2 * pi * j / segments;
      const Vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                   std::sin(theta) * std::sin(phi));
      mesh.vertices.push_back(n * (1 + 0.05 * std::sin(5 * n.x()) * std::sin(4 * n.z())));
    }
  }
  mesh.vertices.emplace_back(0, -1, 0);
  const int last = int(mesh.vertices.size()) - 1;
  auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) mesh.triangles.emplace_back(0, at(1, j + 1), at(1, j));
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      mesh.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  }
  for (int j = 0; j < segments; ++j)
    mesh.triangles.emplace_back(last, at(rings - 1, j), at(rings - 1, j + 1));
  return mesh;
}

// The ball's file (y up, as mesh files are) and its OCCM, built once for the tests.
struct Built {
  std::string dir, mesh, occm;
};
const Built& SmallOccm() {
  static const Built built = [] {
    Built b;
    b.dir = testing::FreshTempDir("occm_cli");
    b.mesh = JoinPath(b.dir, "ball.ply");
    WritePly(b.mesh, ClosedBall(24, 48));
    b.occm = JoinPath(b.dir, "ball.occm");
    const testing::CommandResult result =
        testing::RunRayset(fmt::format("occm build {} -o {} --mosaics 40", b.mesh, b.occm));
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return b;
  }();
  return built;
}

void WriteCameras(const std::string& path, const std::vector<Vec3>& centers) {
  CameraSet set;
  set.base_dir = fs::path(path).parent_path().string();
  set.intrinsics = {80, 60, 70, 70, 40, 30};
  for (std::size_t f = 0; f < centers.size(); ++f) {
    CameraFrame frame;
    frame.file_path = fmt::format("{:04d}.png", f);
    frame.image_path = JoinPath(set.base_dir, frame.file_path);
    // The placed mesh is 1 m tall with its base at the origin: look at its middle.
    frame.camera =
        PinholeCamera(set.intrinsics, LookAt(centers[f], Vec3(0, 0, 0.5), Vec3::UnitZ()));
    set.frames.push_back(frame);
  }
  WriteTransforms(path, set);
}

TEST(OccmCliTest, BuildsAndRendersCameras) {
  const Built& b = SmallOccm();
  ASSERT_TRUE(fs::is_regular_file(b.occm));
  const std::string cams = JoinPath(b.dir, "cams.json");
  WriteCameras(cams, {Vec3(0, -3, 0.5), Vec3(2.5, 1, 0.8)});
  const std::string out = JoinPath(b.dir, "views");
  const testing::CommandResult result =
      testing::RunRayset(fmt::format("occm render {} --cameras {} -o {}", b.occm, cams, out));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const ImageU8 mask = ReadImageGray(JoinPath(out, "0001_mask.png"));
  int object = 0;
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x) object += mask.at(x, y) != 0;
  // The ball fills a good part of the view, not all of it.
  EXPECT_GT(object, 80 * 60 / 10);
  EXPECT_LT(object, 80 * 60);
  EXPECT_TRUE(fs::is_regular_file(JoinPath(out, "0000.png")));
}

TEST(OccmCliTest, OrbitWritesFramesAndVideo) {
  const Built& b = SmallOccm();
  const std::string out = JoinPath(b.dir, "orbit");
  const testing::CommandResult result = testing::RunRayset(
      fmt::format("occm render {} --path orbit --frames 6 --size 64x48 -o {}", b.occm, out));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::vector<std::string> frames;
  for (int f = 0; f < 6; ++f) frames.push_back(JoinPath(out, fmt::format("frame_{:04d}.png", f)));
  testing::ExpectVideoOfFrames(JoinPath(out, "orbit.mp4"), frames);
}

using testing::ExpectOneLineError;

TEST(OccmCliTest, ViewpointsInsideOrAboveAreReportedAndTheRestRendered) {
  const Built& b = SmallOccm();
  const std::string cams = JoinPath(b.dir, "bad_cams.json");
  WriteCameras(cams, {Vec3(0, -3, 0.5), Vec3(0.2, 0, 0.5), Vec3(0, -3, 3)});
  const std::string out = JoinPath(b.dir, "bad_views");
  ExpectOneLineError(fmt::format("occm render {} --cameras {} -o {}", b.occm, cams, out),
                     "2 of 3 frames not rendered");
  EXPECT_TRUE(fs::is_regular_file(JoinPath(out, "0000.png")));
  EXPECT_FALSE(fs::exists(JoinPath(out, "0001.png")));
  const testing::CommandResult inside =
      testing::RunRayset(fmt::format("occm render {} --cameras {} -o {}", b.occm, cams, out));
  EXPECT_NE(inside.output.find("inside the bounding cylinder"), std::string::npos);
}

TEST(OccmCliTest, CorruptForeignAndMissingFilesAreOneLineErrors) {
  const Built& b = SmallOccm();
  const std::string truncated = JoinPath(b.dir, "truncated.occm");
  {
    std::ifstream in(b.occm, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  ExpectOneLineError(
      fmt::format("occm render {} --path orbit -o {}", truncated, JoinPath(b.dir, "t")),
      "truncated");
  ExpectOneLineError(fmt::format("occm render {} --path orbit -o {}", b.mesh, JoinPath(b.dir, "f")),
                     "not an .occm file");
  ExpectOneLineError(fmt::format("occm render {} --path orbit -o {}",
                                 JoinPath(b.dir, "missing.occm"), JoinPath(b.dir, "m")),
                     "no such file");
  ExpectOneLineError(
      fmt::format("occm render {} --path spiral -o {}", b.occm, JoinPath(b.dir, "s")), "orbit");
}

TEST(OccmCliTest, OpenEmptyAndOverwrittenMeshesAreOneLineErrors) {
  const Built& b = SmallOccm();
  ExpectOneLineError(fmt::format("occm build {} -o {}", kBunny, JoinPath(b.dir, "bunny.occm")),
                     "--allow-open");
  const std::string empty = JoinPath(b.dir, "empty.ply");
  std::ofstream(empty) << "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty "
                          "float y\nproperty float z\nelement face 0\nproperty list uchar int "
                          "vertex_indices\nend_header\n";
  ExpectOneLineError(fmt::format("occm build {} -o {}", empty, JoinPath(b.dir, "empty.occm")),
                     "empty.ply");
  ExpectOneLineError(fmt::format("occm build {} -o {}", b.mesh, b.mesh), "input");
  EXPECT_GT(fs::file_size(b.mesh), 1000u);
  ExpectOneLineError(
      fmt::format("occm build {} -o {} --coverage-rays 0", b.mesh, JoinPath(b.dir, "none.occm")),
      "--coverage-rays");
}

TEST(OccmCliTest, CoverageRaysOneBuildsPointSamples) {
  // The default build holds partial coverages on the silhouette; with one ray a cell every hit
  // covers its cell.
  const Built& b = SmallOccm();
  const std::string out = JoinPath(b.dir, "points.occm");
  const testing::CommandResult result = testing::RunRayset(
      fmt::format("occm build {} -o {} --mosaics 40 --coverage-rays 1", b.mesh, out));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  auto partial = [](const raysets::Occm& occm) {
    return std::count_if(occm.coverage_bytes().begin(), occm.coverage_bytes().end(),
                         [](std::uint8_t c) { return c != 0 && c != 255; });
  };
  EXPECT_EQ(partial(raysets::ReadOccm(out)), 0);
  EXPECT_GT(partial(raysets::ReadOccm(b.occm)), 100);
}

TEST(OccmCliTest, OpenMeshBuildsWhenAllowed) {
  const Built& b = SmallOccm();
  const std::string out = JoinPath(b.dir, "bunny.occm");
  const testing::CommandResult result = testing::RunRayset(
      fmt::format("occm build {} -o {} --allow-open --mosaics 24 --depth-bits 16", kBunny, out));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("open mesh ("), std::string::npos) << result.output;
}

}  // namespace
}  // namespace rayset::cli
