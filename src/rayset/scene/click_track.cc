#include "rayset/scene/click_track.h"

#include <cmath>
#include <numbers>

#include "rayset/core/error.h"
#include "rayset/scene/seeded_random.h"

namespace rayset::scene {

void ClickTrackOptions::Check() const {
  CheckInput(sample_rate_hz >= 8000, "audio rate {} Hz must be at least 8000", sample_rate_hz);
  CheckInput(click_frequency_hz > 0 && click_frequency_hz < sample_rate_hz / 2.0,
             "click tone {} Hz must lie below half the rate {} Hz", click_frequency_hz,
             sample_rate_hz);
  CheckInput(click_width_s > 0, "click width {} s must be positive", click_width_s);
  CheckInput(click_amplitude >= 0 && noise_amplitude >= 0 && click_amplitude + noise_amplitude <= 1,
             "click {} and noise {} amplitudes must be >= 0 and sum to at most 1", click_amplitude,
             noise_amplitude);
}

std::vector<double> MakeClickTimes(double begin_s, double end_s, std::uint64_t seed) {
  SeededRandom random(seed);
  std::vector<double> times;
  for (double t = begin_s + random.Uniform(0.1, 0.5); t < end_s; t += random.Uniform(0.25, 0.9))
    times.push_back(t);
  return times;
}

std::vector<float> SynthesizeClickTrack(double start_s, double duration_s,
                                        const std::vector<double>& click_times_s,
                                        const ClickTrackOptions& options, std::uint64_t seed) {
  options.Check();
  CheckInput(std::isfinite(start_s) && std::isfinite(duration_s) && duration_s > 0,
             "audio track of {} s from {} s: the duration must be positive", duration_s, start_s);
  const double rate = options.sample_rate_hz;
  const auto count = std::size_t(std::ceil(duration_s * rate));
  SeededRandom random(seed);
  std::vector<float> samples(count);
  for (float& sample : samples) sample = float(options.noise_amplitude * random.Uniform(-1, 1));
  // Each click reaches 6 widths either side of its time.
  const double reach_s = 6 * options.click_width_s;
  for (const double click_s : click_times_s) {
    const double local_s = click_s - start_s;
    const auto first = std::ptrdiff_t(std::ceil((local_s - reach_s) * rate));
    const auto last = std::ptrdiff_t(std::floor((local_s + reach_s) * rate));
    for (std::ptrdiff_t n = std::max<std::ptrdiff_t>(first, 0);
         n <= last && n < std::ptrdiff_t(count); ++n) {
      const double tau = n / rate - local_s, w = tau / options.click_width_s;
      samples[std::size_t(n)] +=
          float(options.click_amplitude * std::exp(-0.5 * w * w) *
                std::cos(2 * std::numbers::pi * options.click_frequency_hz * tau));
    }
  }
  return samples;
}

}  // namespace rayset::scene
