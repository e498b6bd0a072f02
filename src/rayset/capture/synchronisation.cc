#include "rayset/capture/synchronisation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "rayset/capture/background.h"
#include "rayset/capture/normal_equations.h"
#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"

namespace rayset::capture {
namespace {

// Motion profiles of one camera: profile[k] holds, for each row and then each column of the
// rectified picture k, how many of its pixels move (|picture − background| above the
// threshold, ramping to full weight at twice it); the per-line temporal mean is removed
// afterwards, so that only changes carry weight.
struct MotionProfiles {
  int rows = 0, cols = 0;
  std::vector<std::vector<float>> per_picture;
  double moving_share = 0;  // share of analysed pixels that moved
};

ImageU8 Gray(const ImageU8& rgb) {
  cv::Mat gray;
  cv::cvtColor(ToMat(rgb), gray, cv::COLOR_RGB2GRAY);
  return FromMat<std::uint8_t>(gray);
}

MotionProfiles ComputeProfiles(PictureSequence& pictures, const RectificationMap& map,
                               const ImageU8& common_valid, int count, double threshold,
                               Progress& progress) {
  const ImageU8 background = Gray(map.Apply(MedianPicture(pictures, count)));
  MotionProfiles out;
  out.rows = background.height();
  out.cols = background.width();
  std::int64_t moving = 0, analysed = 0;
  for (int k = 0; k < count; ++k) {
    const ImageU8 picture = Gray(map.Apply(pictures.Picture(k)));
    std::vector<float> profile(out.rows + out.cols, 0.f);
    for (int y = 0; y < out.rows; ++y)
      for (int x = 0; x < out.cols; ++x) {
        if (!common_valid.at(x, y)) continue;
        ++analysed;
        // A soft mask of the moving pixels rather than their contrast: the same object covers
        // the same rows in both views, but in front of different backgrounds.
        const double excess =
            std::abs(int(picture.at(x, y)) - int(background.at(x, y))) - threshold;
        if (excess <= 0) continue;
        ++moving;
        const float weight = float(std::min(1.0, excess / threshold));
        profile[y] += weight;
        profile[out.rows + x] += weight;
      }
    out.per_picture.push_back(std::move(profile));
    progress.Advance();
  }
  const std::size_t length = out.rows + out.cols;
  std::vector<double> mean(length, 0);
  for (const auto& p : out.per_picture)
    for (std::size_t i = 0; i < length; ++i) mean[i] += p[i] / count;
  for (auto& p : out.per_picture)
    for (std::size_t i = 0; i < length; ++i) p[i] -= float(mean[i]);
  out.moving_share = double(moving) / std::max<std::int64_t>(analysed, 1);
  return out;
}

// The profile of the lines [first, first + length) at continuous picture time t (linear
// interpolation); false outside the pictures.
bool SampleProfile(const MotionProfiles& p, double t, int first, int length, float* out) {
  const int n = int(p.per_picture.size());
  if (t < 0 || t > n - 1) return false;
  const int k = std::min(int(std::floor(t)), n - 2);
  const float a = float(t - k);
  const float* p0 = p.per_picture[k].data() + first;
  const float* p1 = p.per_picture[k + 1].data() + first;
  for (int i = 0; i < length; ++i) out[i] = (1 - a) * p0[i] + a * p1[i];
  return true;
}

// Normalised correlation of camera b's profiles at picture time t − shift/2 with camera a's
// at t + shift/2, over the integer t where both exist; -2 when they share too few pictures.
double Correlation(const MotionProfiles& a, const MotionProfiles& b, double shift, int first,
                   int length, int min_pictures) {
  const int n = int(std::min(a.per_picture.size(), b.per_picture.size()));
  std::vector<float> sa(length), sb(length);
  double ab = 0, aa = 0, bb = 0;
  int used = 0;
  for (int t = -n; t < 2 * n; ++t) {
    if (!SampleProfile(a, t + shift / 2, first, length, sa.data()) ||
        !SampleProfile(b, t - shift / 2, first, length, sb.data()))
      continue;
    ++used;
    for (int i = 0; i < length; ++i) {
      ab += double(sa[i]) * sb[i];
      aa += double(sa[i]) * sa[i];
      bb += double(sb[i]) * sb[i];
    }
  }
  if (used < min_pictures || aa <= 0 || bb <= 0) return -2;
  return ab / std::sqrt(aa * bb);
}

PairSync AlignPair(const MotionProfiles& a, const MotionProfiles& b, bool horizontal_pair,
                   int max_shift, int min_pictures) {
  // Horizontal neighbours share rows, vertical ones columns.
  const int first = horizontal_pair ? 0 : a.rows;
  const int length = horizontal_pair ? a.rows : a.cols;
  PairSync pair;
  std::vector<double> scores(2 * max_shift + 1, -2);
  int best = 0;
  for (int s = -max_shift; s <= max_shift; ++s) {
    scores[s + max_shift] = Correlation(a, b, s, first, length, min_pictures);
    if (scores[s + max_shift] > scores[best + max_shift]) best = s;
  }
  // Golden-section search for the fraction of a picture within the best whole shift's
  // neighbours.
  double lo = best - 1.0, hi = best + 1.0;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = Correlation(a, b, x1, first, length, min_pictures);
  double f2 = Correlation(a, b, x2, first, length, min_pictures);
  for (int it = 0; it < 40; ++it) {
    if (f1 > f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = Correlation(a, b, x1, first, length, min_pictures);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = Correlation(a, b, x2, first, length, min_pictures);
    }
  }
  pair.shift_pictures = 0.5 * (lo + hi);
  pair.correlation = std::max(f1, f2);
  if (pair.correlation < scores[best + max_shift]) {
    pair.shift_pictures = best;
    pair.correlation = scores[best + max_shift];
  }
  return pair;
}

// Only the part every camera sees: elsewhere a moving object shows in one camera only.
ImageU8 CommonValidMask(const std::vector<RectificationMap>& maps) {
  ImageU8 common = maps[0].valid().Clone();
  for (const RectificationMap& m : maps)
    for (int y = 0; y < common.height(); ++y)
      for (int x = 0; x < common.width(); ++x) common.at(x, y) &= m.valid().at(x, y);
  return common;
}

// The pairs of grid neighbours, a < b.
std::vector<PairSync> NeighbourPairs(const Rig& rig) {
  std::vector<PairSync> pairs;
  const int n = int(rig.cameras.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const int dc = rig.cameras[b].grid[0] - rig.cameras[a].grid[0];
      const int dr = rig.cameras[b].grid[1] - rig.cameras[a].grid[1];
      if (std::abs(dc) + std::abs(dr) != 1) continue;
      PairSync pair;
      pair.camera_a = a;
      pair.camera_b = b;
      pairs.push_back(pair);
    }
  return pairs;
}

// Throws InputError naming the first camera that the used pairs do not link to camera 0.
void CheckLinked(const Rig& rig, const std::vector<PairSync>& pairs,
                 const std::vector<MotionProfiles>& profiles) {
  const int n = int(rig.cameras.size());
  std::vector<int> reached(n, 0), stack = {0};
  reached[0] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    for (const PairSync& pair : pairs) {
      if (!pair.used || (pair.camera_a != c && pair.camera_b != c)) continue;
      const int other = pair.camera_a == c ? pair.camera_b : pair.camera_a;
      if (!reached[other]) {
        reached[other] = 1;
        stack.push_back(other);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (reached[i]) continue;
    double moving = 0;
    for (const MotionProfiles& p : profiles) moving = std::max(moving, p.moving_share);
    throw InputError(fmt::format(
        "{}: {} cannot be synchronised from the pictures: {} (most moving pixels in any camera: "
        "{:.3g} %); name an event with --sync-event COLxROW:FRAME,...",
        rig.path, rig.cameras[i].Name(),
        moving < 1e-4 ? "there is no moving content"
                      : "its motion profiles do not correlate with its neighbours'",
        100 * moving));
  }
}

// Least squares: (o_b − o_a) = shift for every used pair, Σ o = 0; the pairs' weights are their
// correlations. The offsets of the `n` cameras in pictures; `residual` gets the weighted RMS
// misfit.
Eigen::VectorXd SolveOffsets(const std::vector<PairSync>& pairs, int n, double* residual) {
  Eigen::MatrixXd normal = Eigen::MatrixXd::Ones(n, n);  // the Σ o = 0 row, squared
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (const PairSync& pair : pairs) {
    if (!pair.used) continue;
    const double w = pair.correlation;
    const int a = pair.camera_a, b = pair.camera_b;
    normal(a, a) += w;
    normal(b, b) += w;
    normal(a, b) -= w;
    normal(b, a) -= w;
    rhs(a) -= w * pair.shift_pictures;
    rhs(b) += w * pair.shift_pictures;
  }
  const Eigen::VectorXd offsets = SolveNormalEquations(normal, rhs);
  double squares = 0, weights = 0;
  for (const PairSync& pair : pairs) {
    if (!pair.used) continue;
    const double misfit = offsets(pair.camera_b) - offsets(pair.camera_a) - pair.shift_pictures;
    squares += pair.correlation * misfit * misfit;
    weights += pair.correlation;
  }
  *residual = std::sqrt(squares / std::max(weights, 1e-12));
  return offsets;
}

}  // namespace

std::vector<SyncEvent> ParseSyncEvents(const std::string& text) {
  std::vector<SyncEvent> events;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    SyncEvent event;
    char x = 0, colon = 0;
    std::istringstream in(item);
    in >> event.grid[0] >> x >> event.grid[1] >> colon >> event.frame;
    CheckInput(!in.fail() && x == 'x' && colon == ':' && (in >> std::ws).eof() &&
                   std::isfinite(event.frame) && event.frame >= 0,
               "--sync-event: '{}' is not COLxROW:FRAME with FRAME >= 0 (e.g. 1x0:14.5)", item);
    events.push_back(event);
  }
  CheckInput(!events.empty(), "--sync-event: '{}' names no camera", text);
  return events;
}

RigSync SyncFromEvent(const Rig& rig, const std::vector<SyncEvent>& events) {
  const int n = int(rig.cameras.size());
  std::vector<double> frame(n, -1);
  for (const SyncEvent& e : events) {
    const int i = rig.CameraAt(e.grid[0], e.grid[1]);
    CheckInput(i >= 0, "--sync-event: grid {}x{} is not a camera of {}", e.grid[0], e.grid[1],
               rig.path);
    CheckInput(frame[i] < 0, "--sync-event: {} has two events", rig.cameras[i].Name());
    frame[i] = e.frame;
  }
  double mean = 0;
  for (int i = 0; i < n; ++i) {
    CheckInput(frame[i] >= 0, "--sync-event: {} has no event; name one for every camera",
               rig.cameras[i].Name());
    mean += frame[i] / n;
  }
  RigSync sync;
  sync.method = "event";
  // frame_i / fps + o_i = T for every camera, and Σ o_i = 0: T = mean(frame) / fps.
  for (int i = 0; i < n; ++i) sync.offset_s.push_back((mean - frame[i]) / rig.fps);
  return sync;
}

void PictureSyncOptions::Check() const {
  CheckInput(max_offset_s >= 0 && std::isfinite(max_offset_s),
             "max_offset_s is {}, it must be >= 0", max_offset_s);
  CheckInput(max_pictures >= 8, "max_pictures is {}, it must be >= 8", max_pictures);
  CheckInput(min_overlap > 0 && min_overlap <= 1, "min_overlap is {}, it must lie in (0, 1]",
             min_overlap);
  CheckInput(motion_threshold >= 0, "motion_threshold is {}, it must be >= 0", motion_threshold);
}

PictureSyncResult SyncFromPictures(const Rig& rig, std::vector<PictureSequence>& pictures,
                                   const std::vector<RectificationMap>& maps,
                                   const PictureSyncOptions& options) {
  options.Check();
  const int n = int(rig.cameras.size());
  const int count = std::min(CommonPictureCount(pictures), options.max_pictures);
  CheckInput(count >= 8,
             "{}: synchronising from the pictures needs at least 8 pictures per "
             "camera, the rig has {}",
             rig.path, count);
  const ImageU8 common = CommonValidMask(maps);
  std::vector<MotionProfiles> profiles(n);
  {
    Progress progress("sync: motion profiles", std::int64_t(n) * count);
    ParallelFor(0, n, [&](std::int64_t i) {
      profiles[i] =
          ComputeProfiles(pictures[i], maps[i], common, count, options.motion_threshold, progress);
    });
  }
  const double rate = rig.PictureRate();
  const int min_pictures = std::max(4, int(std::ceil(options.min_overlap * count)));
  const int max_shift =
      std::max(0, std::min(int(std::ceil(options.max_offset_s * rate)), count - min_pictures));

  PictureSyncResult result;
  result.pairs = NeighbourPairs(rig);
  ParallelFor(0, std::int64_t(result.pairs.size()), [&](std::int64_t p) {
    PairSync& pair = result.pairs[p];
    const bool horizontal =
        rig.cameras[pair.camera_a].grid[1] == rig.cameras[pair.camera_b].grid[1];
    const PairSync aligned = AlignPair(profiles[pair.camera_a], profiles[pair.camera_b], horizontal,
                                       max_shift, min_pictures);
    pair.shift_pictures = aligned.shift_pictures;
    pair.correlation = aligned.correlation;
    pair.used = pair.correlation >= options.min_correlation;
  });
  CheckLinked(rig, result.pairs, profiles);
  const Eigen::VectorXd offset_pictures = SolveOffsets(result.pairs, n, &result.residual_pictures);
  result.sync.method = "pictures";
  for (int i = 0; i < n; ++i) result.sync.offset_s.push_back(offset_pictures(i) / rate);
  return result;
}

}  // namespace rayset::capture
