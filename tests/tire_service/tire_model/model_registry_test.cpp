// The registry builds every steady-state model by name from one tire file, and names the
// known models when asked for an unknown one.
#include "deckhand/tire_model/model_registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "deckhand/tire_io/tire_loader.hpp"

namespace deckhand::tire_model {
namespace {

const TireData& main_tire() {
  static const TireData data =
      tire_io::load_tire_data(std::string(DECKHAND_SOURCE_DIR) + "/data/tires/seahawk_main.yaml");
  return data;
}

TEST(ModelRegistry, EveryRegisteredModelIsBuiltByItsNameAndCarriesTheNominalLoad) {
  const auto names = steady_state_model_names();
  ASSERT_EQ(names.size(), 4u);
  for (const auto& name : names) {
    const auto model = make_steady_state_model(name, main_tire());
    EXPECT_EQ(model->name(), name);
    EXPECT_DOUBLE_EQ(model->nominal_load_N(), main_tire().properties.nominal_load_N);
    // Every model agrees on the sign convention: alpha > 0 pushes the tire to the right.
    SlipInputs in;
    in.fz_N = main_tire().properties.nominal_load_N;
    in.mu = main_tire().properties.reference_mu;
    in.alpha_rad = 0.02;
    EXPECT_GT(model->evaluate(in, {}).fy_N, 0.0) << name;
  }
}

TEST(ModelRegistry, UnknownNameListsTheKnownModels) {
  try {
    make_steady_state_model("pacejka89", main_tire());
    FAIL() << "unknown model accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pacejka89"), std::string::npos);
    for (const auto& name : steady_state_model_names()) EXPECT_NE(what.find(name), std::string::npos);
  }
}

TEST(ModelRegistry, NameCheckAndListAgreeWithTheRegisteredNames) {
  std::string list;
  for (const auto& name : steady_state_model_names()) {
    EXPECT_TRUE(is_steady_state_model(name)) << name;
    list += (list.empty() ? "" : ", ") + name;
  }
  EXPECT_EQ(steady_state_model_list(), list);
  EXPECT_FALSE(is_steady_state_model("pacejka89"));
  EXPECT_FALSE(is_steady_state_model(""));
  EXPECT_EQ(unknown_model_message("x"), "unknown tire model 'x' (known: " + list + ")");
}

TEST(ModelRegistry, TransientModelWrapsTheGivenSteadyModel) {
  const auto steady = make_steady_state_model("similarity", main_tire());
  const auto transient = make_transient_model(*steady, main_tire());
  EXPECT_EQ(&transient->steady_state(), steady.get());
}

}  // namespace
}  // namespace deckhand::tire_model
