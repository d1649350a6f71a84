#include "fit_rules.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace deckhand::tire_fit::detail {

namespace {

using tire_model::MagicFormulaCoefficients;

// A parameter within this fraction of its bound range (or absolute, for a zero range) counts as at the bound.
constexpr double kAtBoundTolerance = 1e-6;

#define DECKHAND_FIT_COEFF_ENTRY(section, name, default_value, description) \
  CoefficientInfo{#name, #section, description, &MagicFormulaCoefficients::name},
const CoefficientInfo kAllCoefficients[] = {DECKHAND_MF_NUMERIC_COEFFICIENTS(DECKHAND_FIT_COEFF_ENTRY)};
#undef DECKHAND_FIT_COEFF_ENTRY

// Shape factors C in (0.5, 2): C > 2 would turn the force over past the peak (sin beyond pi).
// Curvatures E <= 1 (the MF is not monotone before the peak for E > 1). Peak and stiffness keep
// the sign of the start (the .tir convention fixes it). Bounds are wide: physical, not priors.
const FitRule kRules[] = {
    {"PCY1", Group::lateral, "-", Bound::range, 0.5, 2.0, Auto::always},
    {"PDY1", Group::lateral, "-", Bound::keep_sign, 0.05, 5.0, Auto::always},
    {"PDY2", Group::lateral, "-", Bound::none, 0, 0, Auto::loads2},
    {"PEY1", Group::lateral, "-", Bound::range, -20.0, 1.0, Auto::always},
    {"PEY2", Group::lateral, "-", Bound::none, 0, 0, Auto::loads2},
    {"PKY1", Group::lateral, "-", Bound::keep_sign, 0.5, 500.0, Auto::always},
    {"PKY2", Group::lateral, "-", Bound::range, 0.05, 100.0, Auto::loads2},
    {"PKY4", Group::lateral, "-", Bound::range, 1.0, 3.0, Auto::never},
    {"PHY1", Group::lateral, "-", Bound::none, 0, 0, Auto::always},
    {"PVY1", Group::lateral, "-", Bound::none, 0, 0, Auto::always},
    {"PKY6", Group::lateral, "1/rad", Bound::none, 0, 0, Auto::camber},
    {"PKY7", Group::lateral, "1/rad", Bound::none, 0, 0, Auto::never},
    {"PVY3", Group::lateral, "1/rad", Bound::none, 0, 0, Auto::camber},
    {"PCX1", Group::longitudinal, "-", Bound::range, 0.5, 2.0, Auto::always},
    {"PDX1", Group::longitudinal, "-", Bound::keep_sign, 0.05, 5.0, Auto::always},
    {"PDX2", Group::longitudinal, "-", Bound::none, 0, 0, Auto::loads2},
    {"PEX1", Group::longitudinal, "-", Bound::range, -20.0, 1.0, Auto::always},
    {"PKX1", Group::longitudinal, "-", Bound::keep_sign, 0.5, 500.0, Auto::always},
    {"PKX2", Group::longitudinal, "-", Bound::none, 0, 0, Auto::loads2},
    {"PKX3", Group::longitudinal, "-", Bound::none, 0, 0, Auto::loads3},
    {"PHX1", Group::longitudinal, "-", Bound::none, 0, 0, Auto::always},
    {"PVX1", Group::longitudinal, "-", Bound::none, 0, 0, Auto::always},
    {"QBZ1", Group::aligning, "-", Bound::range, 0.1, 200.0, Auto::always},
    {"QBZ2", Group::aligning, "-", Bound::none, 0, 0, Auto::loads2},
    {"QCZ1", Group::aligning, "-", Bound::range, 0.3, 2.0, Auto::always},
    {"QDZ1", Group::aligning, "-", Bound::keep_sign, 1e-4, 2.0, Auto::always},
    {"QDZ2", Group::aligning, "-", Bound::none, 0, 0, Auto::loads2},
    {"QEZ1", Group::aligning, "-", Bound::range, -50.0, 1.0, Auto::always},
    {"QEZ2", Group::aligning, "-", Bound::none, 0, 0, Auto::loads2},
    {"QHZ1", Group::aligning, "-", Bound::none, 0, 0, Auto::always},
    // Residual torque Mzr = Dr cos(atan(Br alpha_r)), Br = QBZ10 By Cy. Dr at zero camber (QDZ6)
    // only on request (with Dr ~ 0, Br is not identifiable); Br with camber data, where the
    // camber torque QDZ8 gamma is part of Dr and needs a slip dependence.
    {"QDZ6", Group::aligning, "-", Bound::none, 0, 0, Auto::never},
    {"QBZ10", Group::aligning, "-", Bound::range, 0.0, 50.0, Auto::camber},
    {"QDZ8", Group::aligning, "1/rad", Bound::none, 0, 0, Auto::camber},
    {"QHZ3", Group::aligning, "-", Bound::none, 0, 0, Auto::camber},
    {"QBZ5", Group::aligning, "1/rad", Bound::none, 0, 0, Auto::camber},
    {"QDZ3", Group::aligning, "1/rad", Bound::none, 0, 0, Auto::camber},
};

}  // namespace

bool is_fittable_section(const std::string& section) { return section.find("COEFFICIENTS") != std::string::npos; }

const CoefficientInfo* find_coefficient(const std::string& name) {
  for (const CoefficientInfo& c : kAllCoefficients) {
    if (name == c.name && is_fittable_section(c.section)) return &c;
  }
  return nullptr;
}

const FitRule* find_rule(const std::string& name) {
  for (const FitRule& r : kRules) {
    if (name == r.name) return &r;
  }
  return nullptr;
}

Group group_of(const std::string& name) {
  if (const FitRule* r = find_rule(name)) return r->group;
  // Coefficients without a rule: by their .tir section.
  const CoefficientInfo* c = find_coefficient(name);
  const std::string s = c ? c->section : "";
  if (s == "LATERAL_COEFFICIENTS") return Group::lateral;
  if (s == "LONGITUDINAL_COEFFICIENTS") return Group::longitudinal;
  if (s == "ALIGNING_COEFFICIENTS") return Group::aligning;
  return Group::other;
}

Table<CoefficientInfo> all_coefficients() { return {std::begin(kAllCoefficients), std::end(kAllCoefficients)}; }
Table<FitRule> fit_rules() { return {std::begin(kRules), std::end(kRules)}; }

bool at_bound(double v, const FitRule* r) {
  if (!r || r->bound == Bound::none) return false;
  const double a = r->bound == Bound::range ? v : std::abs(v);   // keep_sign bounds |v|
  const double tol = kAtBoundTolerance * std::max(r->hi - r->lo, 1.0);
  return a <= r->lo + tol || a >= r->hi - tol;
}

}  // namespace deckhand::tire_fit::detail
