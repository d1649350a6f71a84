// The Magic Formula fit's rules: every numeric .tir coefficient (name, section, member) and,
// for the fitted ones, their group (Fx, Fy, Mz), unit, bounds and when they are freed
// automatically (always, with 2 or 3 loads, with camber data, never). Internal to tire_fit.
#pragma once

#include <string>

#include "deckhand/tire_model/magic_formula.hpp"

namespace deckhand::tire_fit::detail {

using Member = double tire_model::MagicFormulaCoefficients::*;

struct CoefficientInfo {
  const char* name;
  const char* section;
  const char* description;
  Member member;
};

// A constant table (begin, end), for range-for.
template <class T>
struct Table {
  const T* first;
  const T* last;
  const T* begin() const { return first; }
  const T* end() const { return last; }
};

// Every numeric coefficient, in .tir order.
Table<CoefficientInfo> all_coefficients();
bool is_fittable_section(const std::string& section);
const CoefficientInfo* find_coefficient(const std::string& name);  // nullptr: unknown or not fittable

enum class Group { lateral, longitudinal, aligning, other };
enum class Bound { none, keep_sign, range };
enum class Auto { always, loads2, loads3, camber, never };

struct FitRule {
  const char* name;
  Group group;
  const char* unit;
  Bound bound;
  double lo, hi;   // range, or |value| range for keep_sign
  Auto rule;
};

// The fitted coefficients' rules.
Table<FitRule> fit_rules();
const FitRule* find_rule(const std::string& name);  // nullptr: no rule (unbounded, never automatic)
Group group_of(const std::string& name);           // by rule, else by .tir section
// v within a small fraction of the rule's bound range of a bound (false without bounds).
bool at_bound(double v, const FitRule* r);

}  // namespace deckhand::tire_fit::detail
