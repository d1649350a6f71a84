#include "deckhand/config/plausible.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace deckhand::config {
namespace {

// One row per Quantity, in enumerator order (checked below).
constexpr std::array<QuantityInfo, static_cast<std::size_t>(Quantity::kCount_)> kTable = {{
    {"mass", "kg", 0.0, 1e6, true, "a 10 t helicopter is 1e4 kg; the heaviest built is 5.6e4 kg"},
    {"moment of inertia", "kg m^2", 0.0, 1e8, true, "a 10 t helicopter's yaw inertia is about 1e5 kg m^2"},
    {"position", "m", -1e4, 1e4, false, "a flight deck is under 100 m long; 10 km is beyond any ship"},
    {"tire dimension", "m", 0.0, 10.0, false, "aircraft tires are under 2 m across"},
    {"deflection", "m", -10.0, 10.0, false, "tire deflections are centimetres"},
    {"force", "N", -1e7, 1e7, false, "100 times the weight of a 10 t helicopter"},
    {"normal load", "N", 0.0, 1e7, false, "100 times the weight of a 10 t helicopter"},
    {"torque", "N m", -1e7, 1e7, false, "100 times a 10 t helicopter's weight on a 10 m arm"},
    {"stiffness", "N/m", 0.0, 1e10, false, "steel-on-steel contact is about 1e9 N/m"},
    {"rotational stiffness", "N m/rad", 0.0, 1e10, false, "tire torsional stiffnesses are about 1e4 N m/rad"},
    {"damping", "N s/m", 0.0, 1e9, false, "tire and probe dampings are under 1e6 N s/m"},
    {"tire slip stiffness", "N/rad", -1e9, 1e9, false, "an aircraft tire's cornering stiffness is about 1e6 N/rad"},
    {"rotational damping", "N m s/rad", 0.0, 1e9, false, "castor dampings are under 1e4 N m s/rad"},
    {"friction coefficient", "", 0.0, 3.0, false, "rubber on any deck or road is below 2"},
    {"duration", "s", 0.0, 1e5, true, "a deck-handling session is minutes; 1e5 s is 28 hours"},
    {"time", "s", -1e5, 1e5, false, "a record of up to 28 hours"},
    {"rate", "Hz", 0.0, 1e5, true, "the real-time frame is 1 kHz; 100 kHz is beyond any logger here"},
    {"speed", "m/s", -1e3, 1e3, false, "the RSD traverses at about 1 m/s"},
    {"acceleration", "m/s^2", -1e3, 1e3, false, "100 g"},
    {"angle", "deg", -36000.0, 36000.0, false, "one hundred turns"},
    {"deck angle", "deg", -90.0, 90.0, false, "a deck rolls or pitches a few degrees; 90 deg is a capsized ship"},
    {"slip angle", "deg", -90.0, 90.0, false, "steady-state tire models are defined up to 90 deg"},
    {"angular rate", "deg/s", -1e5, 1e5, false, "a castor swings at up to about 1000 deg/s"},
    {"wheel spin rate", "rad/s", -1e5, 1e5, false, "a 0.3 m wheel rolling at 100 m/s spins at about 330 rad/s"},
    {"longitudinal slip", "", -1.0, 100.0, false, "-1 is a locked wheel"},
    {"turn slip", "1/m", -1e3, 1e3, false, "a turn of 1 mm radius"},
    {"inflation pressure", "Pa", 0.0, 1e8, true, "aircraft tires are inflated to about 1e6 Pa"},
    {"integrator tolerance", "", 1e-14, 0.1, false, "below 1e-14 is under double precision; above 0.1 is no accuracy"},
    {"Magic Formula coefficient", "", -1e6, 1e6, false, "published coefficients are below 1e3 in magnitude"},
    // Noise sigmas: positive (a sidecar states a known noise), above 1e-9 of the unit (no
    // sensor resolves less; a smaller sigma only overflows the weights 1/sigma).
    {"force noise sigma", "N", 1e-9, 1e6, false, "a load cell's noise is a fraction of its range"},
    {"torque noise sigma", "N m", 1e-9, 1e6, false, "a torque sensor's noise is a fraction of its range"},
    {"length noise sigma", "m", 1e-9, 100.0, false, "position sensors on a deck resolve millimetres"},
    {"angle noise sigma", "deg", 1e-9, 360.0, false, "a full turn of noise says nothing"},
    {"speed noise sigma", "m/s", 1e-9, 100.0, false, "speed sensors resolve mm/s"},
    {"friction noise sigma", "", 1e-9, 3.0, false, "the friction range itself"},
}};

constexpr bool table_matches_enum() {
  // Spot checks that the rows are in enumerator order.
  return kTable[static_cast<std::size_t>(Quantity::kMass_kg)].unit == std::string_view("kg") &&
         kTable[static_cast<std::size_t>(Quantity::kFriction)].name == std::string_view("friction coefficient") &&
         kTable[static_cast<std::size_t>(Quantity::kDuration_s)].name == std::string_view("duration") &&
         kTable[static_cast<std::size_t>(Quantity::kTolerance)].name == std::string_view("integrator tolerance") &&
         kTable[static_cast<std::size_t>(Quantity::kNoiseFriction)].name == std::string_view("friction noise sigma");
}
static_assert(table_matches_enum(), "kTable rows must follow the Quantity enumerators");

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

const QuantityInfo& info(Quantity q) noexcept {
  const auto i = static_cast<std::size_t>(q);
  return kTable[i < kTable.size() ? i : 0];
}

std::optional<Implausible> check(Quantity q, double value) noexcept {
  const QuantityInfo& r = info(q);
  if (!std::isfinite(value)) return Implausible{q, value, Implausible::Kind::kNotFinite};
  if (r.min_exclusive ? !(value > r.min) : value < r.min) return Implausible{q, value, Implausible::Kind::kBelowMin};
  if (value > r.max) return Implausible{q, value, Implausible::Kind::kAboveMax};
  return std::nullopt;
}

std::string range_text(Quantity q) {
  const QuantityInfo& r = info(q);
  std::string s = (r.min_exclusive ? "(" : "[") + number_text(r.min) + ", " + number_text(r.max) + "]";
  if (!r.unit.empty()) s += " " + std::string(r.unit);
  return s;
}

std::string describe(const Implausible& why) {
  const QuantityInfo& r = info(why.quantity);
  const std::string v = number_text(why.value);
  const std::string what = why.kind == Implausible::Kind::kNotFinite ? v + " is not a finite number"
                                                                     : v + " is not a plausible " + std::string(r.name);
  return what + ": allowed " + range_text(why.quantity) + " (" + std::string(r.basis) + ")";
}

}  // namespace deckhand::config
