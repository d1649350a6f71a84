// The one table per guarded message (message_limits.hpp) against the IDL file: every IDL field
// has exactly one row, every checked row has a unit that agrees with its name and a finite
// range, and every row reads the field it names.
#include "deckhand/translate/message_limits.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "deckhand/translate/guard_layout.hpp"
#include "idl_fields.hpp"

namespace deckhand::translate {
namespace {

const test::IdlFile& idl() {
  static const test::IdlFile f(std::string(DECKHAND_SOURCE_DIR) + "/idl/deckhand.idl");
  return f;
}

// A sample of Msg decoded from CDR written from the IDL file: double leaf i = 1000 + i.
template <class Msg>
Msg numbered_sample(const std::string& type) {
  const auto leaves = idl().leaves(type);
  std::map<std::string, double> number;
  for (std::size_t i = 0; i < leaves.size(); ++i) number[leaves[i].path] = 1000.0 + static_cast<double>(i);
  std::vector<char> bytes = idl().cdr(
      type, [&](const std::string& p) { return number.at(p); }, [](const std::string&) { return 0u; });
  eprosima::fastcdr::FastBuffer buffer(bytes.data(), bytes.size());
  eprosima::fastcdr::Cdr c(buffer);
  Msg s;
  s.deserialize(c);
  return s;
}

// The unit a name's suffix states (style: units in the names), "" if it states none.
std::string unit_of_suffix(const std::string& name) {
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_mps2", "m/s^2"}, {"_radps", "rad/s"}, {"_mps", "m/s"}, {"_Nm", "N m"},
      {"_rad", "rad"},    {"_s", "s"},         {"_m", "m"},     {"_N", "N"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) return unit;
  }
  return "";
}

template <class Msg, class Element>
void expect_rows_cover_the_idl(const MessageLimits<Msg, Element>& limits, const std::string& type) {
  ASSERT_TRUE(idl().has_struct(type)) << type;
  const GuardLayout<Msg, Element> layout(limits);
  std::map<std::string, int> rows;
  for (const std::string& name : layout.all_fields()) ++rows[name];
  std::map<std::string, int> in_idl;
  for (const test::IdlLeaf& leaf : idl().leaves(type)) {
    ++in_idl[leaf.path];
    EXPECT_EQ(rows[leaf.path], 1) << type << "." << leaf.path << ": a field of the IDL needs exactly one row in "
                                  << "transport/translate/src/message_limits.cpp";
  }
  for (const auto& [name, n] : rows) {
    EXPECT_EQ(in_idl.count(name), 1u) << type << ": row " << name << " is not a field of idl/deckhand.idl";
  }
  EXPECT_STREQ(limits.topic, type.c_str());
}

TEST(MessageLimits, EveryFieldOfEveryGuardedIdlMessageHasExactlyOneRow) {
  expect_rows_cover_the_idl(vehicle_state_limits(), "VehicleState");
  expect_rows_cover_the_idl(tire_forces_limits(), "TireForces");
  expect_rows_cover_the_idl(rsd_command_limits(), "RsdCommand");
  expect_rows_cover_the_idl(rsd_state_limits(), "RsdState");
  expect_rows_cover_the_idl(ship_motion_limits(), "ShipMotion");
  expect_rows_cover_the_idl(sim_control_limits(), "SimControl");
}

template <class S>
void expect_sane_rows(const FieldList<S>& rows, const char* topic, bool is_element) {
  int arrays = 0;
  for (const FieldLimit<S>& f : rows) {
    const std::string name(f.name);
    const bool checked = f.on_violation == OnViolation::kRejectSample;
    EXPECT_EQ(checked, f.read != nullptr) << topic << "." << name << ": a checked row reads its value, no other";
    if (f.on_violation == OnViolation::kEachElement) {
      ++arrays;
      EXPECT_FALSE(is_element) << topic << "." << name << ": arrays of structs nest one level only";
    }
    if (!checked) {
      EXPECT_STREQ(f.unit, "") << topic << "." << name;
      continue;
    }
    EXPECT_TRUE(std::isfinite(f.min) && std::isfinite(f.max) && f.min < f.max) << topic << "." << name;
    EXPECT_STRNE(f.unit, "") << topic << "." << name << ": a number has a unit (\"1\" if dimensionless)";
    const std::string stated = unit_of_suffix(name);
    if (!stated.empty()) {
      EXPECT_EQ(stated, f.unit) << topic << "." << name;
    }
  }
  EXPECT_LE(arrays, 1) << topic;
}

TEST(MessageLimits, CheckedRowsHaveAUnitAgreeingWithTheirNameAndAFiniteRange) {
  expect_sane_rows(vehicle_state_limits().fields, "VehicleState", false);
  expect_sane_rows(vehicle_state_limits().element_fields, "WheelContact", true);
  expect_sane_rows(tire_forces_limits().fields, "TireForces", false);
  expect_sane_rows(tire_forces_limits().element_fields, "WheelForces", true);
  expect_sane_rows(rsd_command_limits().fields, "RsdCommand", false);
  expect_sane_rows(rsd_state_limits().fields, "RsdState", false);
  expect_sane_rows(ship_motion_limits().fields, "ShipMotion", false);
  expect_sane_rows(sim_control_limits().fields, "SimControl", false);
}

template <class Msg, class Element>
void expect_rows_read_their_field(const MessageLimits<Msg, Element>& limits, const std::string& type) {
  const Msg s = numbered_sample<Msg>(type);
  const auto leaves = idl().leaves(type);
  std::map<std::string, double> number;
  for (std::size_t i = 0; i < leaves.size(); ++i) number[leaves[i].path] = 1000.0 + static_cast<double>(i);
  const GuardLayout<Msg, Element> layout(limits);
  std::vector<double> v(realtime::InputGuard::kMaxFields);
  const std::size_t n = layout.read(s, v.data(), v.size());
  ASSERT_EQ(n, layout.table().count) << type;
  ASSERT_GT(n, 0u) << type;
  for (std::size_t k = 0; k < n; ++k) {
    const std::string name = layout.table().fields[k].name;
    ASSERT_EQ(number.count(name), 1u) << type << "." << name;
    EXPECT_EQ(v[k], number.at(name)) << type << "." << name << " reads another field";
  }
}

TEST(MessageLimits, EveryCheckedRowReadsTheIdlFieldItNames) {
  expect_rows_read_their_field(vehicle_state_limits(), "VehicleState");
  expect_rows_read_their_field(tire_forces_limits(), "TireForces");
  expect_rows_read_their_field(rsd_command_limits(), "RsdCommand");
  expect_rows_read_their_field(rsd_state_limits(), "RsdState");
  expect_rows_read_their_field(ship_motion_limits(), "ShipMotion");
  expect_rows_read_their_field(sim_control_limits(), "SimControl");
}

TEST(MessageLimits, TheStampRulesAreTheReadersContract) {
  // sim_core: a command may repeat its step but never come from the core's future.
  EXPECT_TRUE(rsd_command_limits().stamp.stamped);
  EXPECT_FALSE(rsd_command_limits().stamp.strictly_newer);
  EXPECT_EQ(rsd_command_limits().stamp.max_lead_steps, 0u);
  // The tire answer's step is checked by the core itself (it waits for one step); SimControl
  // has no stamp.
  EXPECT_FALSE(tire_forces_limits().stamp.stamped);
  EXPECT_FALSE(sim_control_limits().stamp.stamped);
  EXPECT_EQ(sim_control_limits().step, nullptr);
  // Followed states: strictly newer, any lead (frames may be missed).
  for (const realtime::StampRule& r :
       {vehicle_state_limits().stamp, rsd_state_limits().stamp, ship_motion_limits().stamp}) {
    EXPECT_TRUE(r.stamped && r.strictly_newer);
    EXPECT_EQ(r.max_lead_steps, realtime::StampRule::kAny);
  }
}

}  // namespace
}  // namespace deckhand::translate
