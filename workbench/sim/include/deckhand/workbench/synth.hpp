// Synthetic measurements for the hidden-effect tests and the shipped example: a truth
// run of sim_core through the workbench's own SimRunner, driven by the sampled inputs
// the measurement will contain (so truth and model differ only by what is hidden, not by
// how the claw path is reconstructed), for a scenario with chosen effects on and their
// parameters (optionally
// another tire model as the truth tire, e.g. the brush model, so that the truth is not
// the model's own form; optionally another deck friction than the sidecar states),
// sampled like a real logger would: a lower and optionally uneven sample rate, gaps,
// Gaussian sensor noise and constant biases per channel. The answer key (what was
// hidden) goes to a separate file, never into the sidecar.
//
// Sampling: outputs at t_k = (k + jitter u_k / 2) dt, u_k uniform in [-1, 1], up to the
// scenario's duration; inputs (the claw logger) on their own uniform grid at input_rate_hz,
// in the same CSV (output cells empty on input-only rows, as the format allows) - the claw
// velocity steps at the legs' kinks, and the probe force with it, so the model needs the
// claw path finely; samples inside a gap [a, b) are dropped (all channels). The
// truth output table (at truth_output_rate_hz) is interpolated linearly onto the sample
// times (angles unwrapped first, castor re-wrapped to (-180, 180]). Deck heave/surge
// acceleration is not a measurement channel, so the truth does not have it either. Inputs are evaluated
// from the scenario's input schedule at the sample times, without noise (claw, RSD
// command, deck roll/pitch, deck_mu if it varies, brakes if used). Noise: y + b + sigma n,
// n standard normal (Box-Muller on a 64-bit Mersenne Twister: deterministic per seed).
// Sensor models of a real trial file, each optional: noise on the logged inputs (the truth
// is driven by the clean inputs, the file gets them with noise, the sidecar states the
// sigma), a small constant deck heel (added to the deck roll the truth feels and the file
// logs), heading wrapped to (-180, 180] like the castor, jitter and gaps (above).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "deckhand/workbench/measurement.hpp"

namespace deckhand::workbench {

// Sensor noise sigma used when a written output channel is given none (canonical units):
// load cell of the probe ~ 1 % of a 10 kN range, encoders, a deck tracking system.
constexpr double kDefaultForceNoise_N = 60.0;
constexpr double kDefaultAngleNoise_deg = 0.05;
constexpr double kDefaultPositionNoise_m = 0.002;
constexpr double kDefaultDeflectionNoise_m = 0.0005;
constexpr double kDefaultLoadNoise_N = 200.0;

struct SynthConfig {
  std::string scenario;                         // scenario file (data/scenarios/*.yaml)
  std::string effects;                          // truth switches relative to the default ("+turn_slip")
  std::vector<std::tuple<std::string, std::string, double>> effect_parameters;  // (effect, parameter, value)
  std::vector<std::pair<std::string, std::string>> effect_channels;             // (effect, channel)
  std::optional<std::string> truth_tire;        // e.g. "brush" (both axles); default: the scenario's
  std::optional<double> truth_deck_mu;          // the real deck friction; the sidecar keeps the scenario's
  std::optional<double> duration_s;             // shorter than the scenario (tests)
  double truth_output_rate_hz = 200.0;          // truth table rate before sampling (= SimRunner's)
  double sample_rate_hz = 25.0;
  double jitter = 0.0;                          // [0, 0.9]: uneven sampling
  double input_rate_hz = 100.0;                 // input logger rate (0: inputs only at output samples)
  std::vector<std::pair<double, double>> gaps;  // [start_s, end_s): no samples
  std::vector<std::string> outputs = {"probe_fx_N", "probe_fy_N", "heading_deg", "castor_deg", "pos_x_m", "pos_y_m"};
  std::map<std::string, double> noise;          // column -> sigma (default by dimension)
  std::map<std::string, double> bias;           // column -> constant offset (hidden)
  std::map<std::string, double> input_noise;    // input column -> sigma (e.g. claw_x_m: 2e-4)
  double deck_heel_deg = 0.0;                   // constant deck roll offset (truth and file)
  bool wrap_heading = false;                    // log heading wrapped to (-180, 180]
  bool noise_in_sidecar = true;                 // state the sigmas in the sidecar (a known logger)
  unsigned long long seed = 1;
};

struct SynthResult {
  Measurement measurement;
  std::string answer_key_yaml;                  // what was hidden (for the answers file)
};

// Throws on a bad scenario, an unknown effect / parameter / channel, or a failed truth run,
// and (std::invalid_argument, before any work) on options outside their plausible ranges:
// jitter outside [0, 0.9], a duration longer than the scenario's, a gap covering t = 0 or
// ending before it starts, noise sigmas that a sidecar could not state (0 only with
// noise_in_sidecar = false), biases, rates or deck friction out of range, contradictory
// effect switches, more than 1e7 rows. Without an input grid the first sample is at 0.
SynthResult synthesize(const SynthConfig& config);

// Writes csv + sidecar and the answer key; creates folders as needed. The written
// measurement is read back with the reader's rules (what synth writes, compare reads).
void write_synth(const SynthResult& result, const std::string& csv_path, const std::string& answer_key_path);

// Default sigma of a column (by its channel's dimension).
double default_noise_sigma(const std::string& column);

}  // namespace deckhand::workbench
