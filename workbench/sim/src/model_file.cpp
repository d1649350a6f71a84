#include "deckhand/workbench/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

#include "deckhand/config/yaml_reader.hpp"
#include "deckhand/sim_core/effects/switch_spec.hpp"
#include "deckhand/tire_model/model_registry.hpp"

namespace deckhand::workbench {

namespace {

using config::Quantity;
using config::Range;
using config::YamlMap;

ModelFile read(YamlMap& top) {
  ModelFile mf;
  mf.setup.effects = top.string_or("effects", "");
  if (const auto bad = sim_core::switch_spec_problem(mf.setup.effects)) top.fail("effects", *bad);
  if (top.has("effect_parameters")) {
    YamlMap ep = top.map("effect_parameters");
    for (const std::string& effect : ep.keys()) {
      YamlMap pm = ep.map(effect);
      // Effect parameters have their own bounds (checked by the effect set); here only
      // that they are finite numbers.
      for (const std::string& name : pm.keys()) mf.setup.effect_parameters.emplace_back(effect, name, pm.number(name));
      pm.finish();
    }
    ep.finish();
  }
  if (top.has("effect_channels")) {
    YamlMap ec = top.map("effect_channels");
    for (const std::string& effect : ec.keys()) mf.setup.effect_channels.emplace_back(effect, ec.string(effect));
    ec.finish();
  }
  if (top.has("deck_mu")) mf.setup.deck_mu = top.number("deck_mu", Quantity::kFriction, Range::positive());
  if (top.has("tires")) {
    YamlMap t = top.map("tires");
    if (t.has("model")) {
      const std::string name = t.string("model");
      // Names from the tire model registry, checked at load so that the error names the line.
      if (!tire_model::is_steady_state_model(name)) t.fail("model", tire_model::unknown_model_message(name));
      mf.runner.tire_model = name;
    }
    mf.runner.transient = t.boolean_or("transient", mf.runner.transient);
    t.finish();
  }
  if (top.has("integrator")) {
    YamlMap i = top.map("integrator");
    mf.runner.integrator.rtol = i.number_or("rtol", mf.runner.integrator.rtol, Quantity::kTolerance);
    mf.runner.integrator.atol = i.number_or("atol", mf.runner.integrator.atol, Quantity::kTolerance);
    i.finish();
  }
  top.finish();
  return mf;
}

}  // namespace

ModelFile read_model_file(const std::string& path) {
  YamlMap top = YamlMap::load_file(path);
  return read(top);
}

ModelFile parse_model_file(const std::string& text, const std::string& file_name) {
  YamlMap top = YamlMap::parse(text, file_name);
  return read(top);
}

void write_model_file(const std::string& path, const ModelFile& model) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  out << YAML::Key << "effects" << YAML::Value << model.setup.effects;
  if (!model.setup.effect_parameters.empty()) {
    out << YAML::Key << "effect_parameters" << YAML::Value << YAML::BeginMap;
    // Group by effect, keeping the last value of a repeated parameter.
    std::vector<std::string> order;
    std::map<std::string, std::map<std::string, double>> by;
    for (const auto& [e, p, v] : model.setup.effect_parameters) {
      if (!by.count(e)) order.push_back(e);
      by[e][p] = v;
    }
    for (const auto& e : order) {
      out << YAML::Key << e << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& [p, v] : by[e]) out << YAML::Key << p << YAML::Value << v;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  if (!model.setup.effect_channels.empty()) {
    out << YAML::Key << "effect_channels" << YAML::Value << YAML::BeginMap;
    for (const auto& [e, c] : model.setup.effect_channels) out << YAML::Key << e << YAML::Value << c;
    out << YAML::EndMap;
  }
  if (model.setup.deck_mu) out << YAML::Key << "deck_mu" << YAML::Value << *model.setup.deck_mu;
  out << YAML::Key << "tires" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "model" << YAML::Value
      << model.runner.tire_model.value_or("mf") << YAML::Key << "transient" << YAML::Value << model.runner.transient
      << YAML::EndMap;
  out << YAML::EndMap;
  std::ofstream f(path);
  f << "# deckhand model configuration (workbench/sim/include/deckhand/workbench/model_file.hpp)\n" << out.c_str() << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace deckhand::workbench
