#include "rayset/capture/calibration.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"

namespace rayset::capture {

void CalibrationOptions::Check() const {
  CheckInput(min_boards >= 3, "calibration needs at least 3 boards, min_boards is {}", min_boards);
}

std::vector<Vec2> FindBoardCorners(const ImageU8& gray, const std::array<int, 2>& inner_corners) {
  CheckInput(gray.channels() == 1, "board detection needs a grey image, it has {} channels",
             gray.channels());
  const cv::Mat image = ToMat(gray);
  const cv::Size pattern(inner_corners[0], inner_corners[1]);
  std::vector<cv::Point2f> corners;
  const bool found = cv::findChessboardCorners(
      image, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  if (!found) return {};
  // The refinement window spans less than a square: half the smallest corner spacing, at most
  // 11x11 pixels.
  double spacing = 1e9;
  for (int r = 0; r < pattern.height; ++r)
    for (int c = 0; c + 1 < pattern.width; ++c)
      spacing = std::min<double>(
          spacing, cv::norm(corners[r * pattern.width + c + 1] - corners[r * pattern.width + c]));
  const int half = std::clamp(int(spacing / 4), 2, 5);
  cv::cornerSubPix(image, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 1e-3));
  std::vector<Vec2> out;
  out.reserve(corners.size());
  // OpenCV puts pixel centres at integer coordinates; rayset at i + 0.5.
  for (const cv::Point2f& p : corners) out.emplace_back(p.x + 0.5, p.y + 0.5);
  return out;
}

Calibration CalibrateFromBoards(const BoardSpec& board, const CalibrationOptions& options) {
  options.Check();
  const int n = int(board.images.size());
  std::vector<std::vector<Vec2>> found(n);
  std::vector<std::array<int, 2>> sizes(n);
  {
    Progress progress("calibration: finding boards", n);
    ParallelFor(0, n, [&](std::int64_t i) {
      const ImageU8 gray = ReadImageGray(board.images[i]);
      sizes[i] = {gray.width(), gray.height()};
      found[i] = FindBoardCorners(gray, board.inner_corners);
      progress.Advance();
    });
  }
  Calibration result;
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  for (int i = 0; i < n; ++i) {
    CheckInput(sizes[i] == sizes[0], "{} is {}x{} but {} is {}x{}; board images share one size",
               board.images[i], sizes[i][0], sizes[i][1], board.images[0], sizes[0][0],
               sizes[0][1]);
    if (found[i].empty()) {
      result.boards_not_found.push_back(board.images[i]);
      continue;
    }
    result.boards_used.push_back(board.images[i]);
    std::vector<cv::Point3f> object;
    for (int r = 0; r < board.inner_corners[1]; ++r)
      for (int c = 0; c < board.inner_corners[0]; ++c)
        object.emplace_back(float(c * board.square_m), float(r * board.square_m), 0.f);
    object_points.push_back(std::move(object));
    std::vector<cv::Point2f> corners;
    // Back to OpenCV's pixel convention for calib3d.
    for (const Vec2& p : found[i]) corners.emplace_back(float(p.x() - 0.5), float(p.y() - 0.5));
    image_points.push_back(std::move(corners));
  }
  if (int(result.boards_used.size()) < options.min_boards) {
    std::string missing;
    for (const std::string& f : result.boards_not_found)
      missing += (missing.empty() ? "" : ", ") + f;
    throw InputError(fmt::format(
        "{}: a {}x{} board is found in {} of {} images, calibration needs at least {} (not found "
        "in: {})",
        board.images_glob, board.inner_corners[0], board.inner_corners[1],
        result.boards_used.size(), n, options.min_boards, missing));
  }

  // Zhang's model as Appendix B: k1, k2 (and p1, p2 when asked), no k3.
  int flags = cv::CALIB_FIX_K3;
  if (!options.tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  cv::Mat camera_matrix, distortion;
  std::vector<cv::Mat> rvecs, tvecs;
  result.rms_px =
      cv::calibrateCamera(object_points, image_points, cv::Size(sizes[0][0], sizes[0][1]),
                          camera_matrix, distortion, rvecs, tvecs, flags);
  Intrinsics& k = result.intrinsics;
  k.width = sizes[0][0];
  k.height = sizes[0][1];
  k.fx = camera_matrix.at<double>(0, 0);
  k.fy = camera_matrix.at<double>(1, 1);
  k.cx = camera_matrix.at<double>(0, 2) + 0.5;
  k.cy = camera_matrix.at<double>(1, 2) + 0.5;
  k.k1 = distortion.at<double>(0);
  k.k2 = distortion.at<double>(1);
  k.p1 = options.tangential ? distortion.at<double>(2) : 0;
  k.p2 = options.tangential ? distortion.at<double>(3) : 0;
  if (!std::isfinite(result.rms_px) || k.fx <= 0 || k.fy <= 0)
    throw InputError(fmt::format("{}: calibration failed (reprojection RMS {} px)",
                                 board.images_glob, result.rms_px));
  return result;
}

Intrinsics ScaleIntrinsics(const Intrinsics& intrinsics, double scale) {
  Intrinsics k = intrinsics;
  k.width = int(std::lround(intrinsics.width * scale));
  k.height = int(std::lround(intrinsics.height * scale));
  k.fx *= scale;
  k.fy *= scale;
  k.cx *= scale;
  k.cy *= scale;
  return k;
}

}  // namespace rayset::capture
