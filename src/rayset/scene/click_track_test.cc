#include "rayset/scene/click_track.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

// The centre of energy of the track within ±3 ms of `around_s` (track time), in seconds.
double EnergyCentre(const std::vector<float>& track, double rate, double around_s) {
  double sum = 0, weighted = 0;
  for (auto n = std::ptrdiff_t((around_s - 0.003) * rate); n <= (around_s + 0.003) * rate; ++n) {
    const double e = double(track[std::size_t(n)]) * track[std::size_t(n)];
    sum += e;
    weighted += e * (n / rate);
  }
  return weighted / sum;
}

TEST(ClickTrackTest, ClicksSitAtTheirTimesLessTheStartToAFractionOfASample) {
  ClickTrackOptions options;
  options.noise_amplitude = 0;
  const std::vector<double> clicks = {0.2, 0.731234, 1.5};
  // A recorder started 0.1234567 s late hears every click that much earlier.
  const double start_s = 0.1234567;
  const std::vector<float> track = SynthesizeClickTrack(start_s, 2, clicks, options, 1);
  ASSERT_EQ(track.size(), 96000u);
  for (const double click : clicks)
    EXPECT_NEAR(EnergyCentre(track, 48000, click - start_s), click - start_s, 1e-6) << click;
}

TEST(ClickTrackTest, NoiseStaysWithinItsAmplitudeAndClickTimesAreIrregular) {
  const ClickTrackOptions options;
  const std::vector<float> quiet = SynthesizeClickTrack(0, 1, {}, options, 5);
  for (const float sample : quiet) EXPECT_LE(std::abs(sample), options.noise_amplitude);
  const std::vector<double> times = MakeClickTimes(-1, 10, 9);
  ASSERT_GT(times.size(), 10u);
  EXPECT_GE(times.front(), -1);
  EXPECT_LT(times.back(), 10);
  for (std::size_t i = 1; i < times.size(); ++i) {
    EXPECT_GE(times[i] - times[i - 1], 0.25);
    EXPECT_LT(times[i] - times[i - 1], 0.9);
  }
}

TEST(ClickTrackTest, BadOptionsAreNamed) {
  ClickTrackOptions options;
  options.click_frequency_hz = 30000;
  try {
    SynthesizeClickTrack(0, 1, {}, options, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "click tone 30000 Hz must lie below half the rate 48000 Hz");
  }
}

}  // namespace
}  // namespace rayset::scene
