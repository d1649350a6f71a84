// The shipped example measurement (data/measurements/deck_trial_07, the workbench story of
// scripts/story.sh) agrees with the model it claims to come from: the model with its answer
// key's hidden effect reproduces it to the noise, and the default model does not. A change of
// the physics that moves the truth fails here first: regenerate the file with the command in
// docs/workbench.md ("The shipped example") and re-check the story's figures.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <string>

#include "deckhand/workbench/compare.hpp"
#include "deckhand/workbench/measurement.hpp"
#include "deckhand/workbench/sim_runner.hpp"

namespace wb = deckhand::workbench;

namespace {

const std::string kData = std::string(DECKHAND_SOURCE_DIR) + "/data/measurements/";

// The answer key's hidden effects as a model set-up.
wb::ModelSetup answer_key_model(const std::string& path) {
  const YAML::Node key = YAML::LoadFile(path);
  wb::ModelSetup m;
  for (const auto& e : key["hidden_effects"]) {
    const std::string name = e["name"].as<std::string>();
    m.effects += (m.effects.empty() ? "+" : ",+") + name;
    for (const auto& p : e["parameters"]) {
      m.effect_parameters.emplace_back(name, p.first.as<std::string>(), p.second.as<double>());
    }
  }
  return m;
}

}  // namespace

TEST(ShippedExample, AnswerKeyModelReproducesTheStoryMeasurementToTheNoise) {
  const wb::Measurement m = wb::read_measurement(kData + "deck_trial_07.csv");
  const wb::ModelSetup truth = answer_key_model(kData + "answers/deck_trial_07.answers.yaml");
  ASSERT_EQ(truth.effects, "+turn_slip");
  const wb::SimRunner runner;
  const wb::CompareResult at_truth = wb::compare(m, runner.run(m, truth));
  const wb::CompareResult baseline = wb::compare(m, runner.run(m, {}));
  ASSERT_EQ(at_truth.channels.size(), 6u);
  double worst_baseline = 0.0;
  for (std::size_t i = 0; i < at_truth.channels.size(); ++i) {
    const auto& c = at_truth.channels[i];
    ASSERT_TRUE(c.metrics.rms_over_noise.has_value()) << c.column;
    // Residual = the sensor noise alone: RMS/sigma ~ 1, relative spread 1/sqrt(2 n) ~ 0.04
    // for n = 335; 0.3 as in SimRunner.ReproducesASynthesisedDefaultModelToWithinItsNoise.
    EXPECT_NEAR(*c.metrics.rms_over_noise, 1.0, 0.3) << c.column << ": regenerate the shipped example";
    worst_baseline = std::max(worst_baseline, baseline.channels[i].metrics.rms_over_noise.value_or(0.0));
  }
  // The hidden effect shows: without it the model is far from the data somewhere.
  EXPECT_GT(worst_baseline, 10.0);
}
