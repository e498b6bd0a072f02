#pragma once

#include <cstdint>
#include <vector>

namespace rayset::scene {

// A synthetic audio track of sharp events (claps, a ball on a bat) for synchronising a rig by
// its sound: each event is a click, a 2 kHz tone under a Gaussian envelope, on faint noise.
struct ClickTrackOptions {
  int sample_rate_hz = 48000;
  double click_frequency_hz = 2000;
  // Standard deviation of a click's Gaussian envelope.
  double click_width_s = 0.0005;
  // Peak amplitude of a click and of the uniform noise under it, full scale being 1.
  double click_amplitude = 0.8;
  double noise_amplitude = 0.02;
  // Throws InputError for a rate below 8 kHz, a tone at or above half the rate, or amplitudes
  // outside [0, 1].
  void Check() const;
};

// Event times in [begin_s, end_s), irregularly spaced (0.25 to 0.9 s apart) so that no shift of
// one track against another but the true one lines all the clicks up.
std::vector<double> MakeClickTimes(double begin_s, double end_s, std::uint64_t seed);

// The track a recorder started at `start_s` (rig clock) hears for `duration_s`: sample n at
// start_s + n / rate. The clicks are evaluated at their exact times, so a sub-sample offset
// shifts them by that much; the noise is drawn from `seed`.
std::vector<float> SynthesizeClickTrack(double start_s, double duration_s,
                                        const std::vector<double>& click_times_s,
                                        const ClickTrackOptions& options, std::uint64_t seed);

}  // namespace rayset::scene
