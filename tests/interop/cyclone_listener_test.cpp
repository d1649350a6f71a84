// Issue #7 interoperability: a subscriber built on Eclipse Cyclone DDS
// (interop/cyclone/cyclone_vehicle_listener, type support from Cyclone's idlc) reads the
// VehicleState that sim_core (Fast DDS 2.9) publishes, and the values arrive intact.
//
// One run: cyclone_vehicle_listener, tire_service and sim_core (real time, case 3, 4 s) on
// their own domain, loopback only. The listener's samples are checked
//   - against the run's own CSV (sim_core --out, one row every 20th frame at 50 Hz, written
//     with 17 significant digits): at the same steps the state is the same double, bit for
//     bit (positions, velocities, claw, probe forces) or to 1e-12 where the CSV holds degrees;
//   - against physics: on the level deck of case 3 the three normal loads carry the weight
//     (9000 kg * g0) within 1 %; the stamp is step * frame_dt_s; booleans after doubles
//     (claw_drive, degraded) are where the IDL puts them (a layout slip would shift every
//     later field and fail the comparisons above).
// Every process is stopped and stale Fast DDS shared-memory files are removed in TearDown,
// also when a check fails.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "deckhand/launch/process_set.hpp"
#include "deckhand/test_support/child_process.hpp"
#include "deckhand/sim_core/io/csv_table.hpp"
#include "deckhand/numeric/constants.hpp"

namespace {

namespace fs = std::filesystem;
using deckhand::test_support::ChildOptions;
using deckhand::test_support::ChildProcess;
using namespace std::chrono_literals;

constexpr const char* kDomainId = "150";   // this test's own DDS domain
using deckhand::numeric::kPi;
constexpr double kWeightN = 9000.0 * 9.80665;  // data/vehicles: mass_kg 9000, level deck
constexpr int kSamples = 1000;             // listener samples (1 s of the 1 kHz stream)
constexpr int kOutputEvery = 20;           // 1 kHz frames, 50 Hz CSV rows
constexpr const char* kVehicleId = "7";    // not the default (1): the @key must travel too

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CycloneInterop : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(DECKHAND_TEST_BINARY_DIR) / "cyclone_interop_run";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  void TearDown() override {
    // Stop in reverse order of start; then the set removes what a killed process left in
    // /dev/shm of this test's domain (only files no live process holds).
    for (auto it = children_.rbegin(); it != children_.rend(); ++it) (*it)->stop();
    children_.clear();
    set_.stop_all();
  }

  ChildProcess& start(const std::string& log_name, std::vector<std::string> argv) {
    ChildOptions o;
    o.argv = std::move(argv);
    o.env["DECKHAND_DOMAIN_ID"] = kDomainId;
    o.env["ROS_DISCOVERY_SERVER"] = std::nullopt;  // would turn Fast DDS into a discovery client
    o.env["CYCLONEDDS_URI"] = std::nullopt;        // the listener's built-in loopback config
    o.stdout_path = (dir_ / (log_name + ".out")).string();
    o.stderr_path = (dir_ / (log_name + ".err")).string();
    children_.push_back(std::make_unique<ChildProcess>(set_, o));
    return *children_.back();
  }

  std::string logs(const std::string& name) const {
    return "--- " + name + " stdout:\n" + read_file(dir_ / (name + ".out")).substr(0, 2000) + "\n--- " + name +
           " stderr:\n" + read_file(dir_ / (name + ".err")).substr(0, 4000) + "\n";
  }

  fs::path dir_;
  deckhand::launch::ProcessSet set_;
  std::vector<std::unique_ptr<ChildProcess>> children_;
};

TEST_F(CycloneInterop, CycloneListenerReadsSimCoreVehicleStateIntact) {
  const std::string listener_exe = DECKHAND_CYCLONE_LISTENER;
  if (listener_exe.empty()) {
    GTEST_SKIP() << "Cyclone DDS (cyclonedds-dev, cyclonedds-tools) was not found when the build was configured: "
                    "cyclone_vehicle_listener is not built. Install them with scripts/setup-debian.sh and "
                    "reconfigure.";
  }
  const std::string scenario = std::string(DECKHAND_SOURCE_DIR) + "/data/scenarios/case3_straighten.yaml";
  const fs::path run_csv = dir_ / "run.csv";

  ChildProcess& listener =
      start("listener", {listener_exe, "--count", std::to_string(kSamples), "--timeout", "30", "--vehicle-id", kVehicleId});
  start("tire_service", {DECKHAND_TIRE_SERVICE, "--scenario", scenario, "--quiet"});
  ChildProcess& core = start("sim_core", {DECKHAND_SIM_CORE, scenario, "--mode", "realtime", "--duration", "4",
                                          "--vehicle-id", kVehicleId, "--no-realtime-priority", "--quiet",
                                          "--out", run_csv.string()});

  const std::optional<int> core_rc = core.wait_for(60s);
  ASSERT_TRUE(core_rc.has_value()) << "sim_core did not finish a 4 s run within 60 s\n" << logs("sim_core");
  ASSERT_EQ(*core_rc, 0) << logs("sim_core") << logs("tire_service");
  const std::optional<int> listener_rc = listener.wait_for(30s);
  ASSERT_TRUE(listener_rc.has_value()) << logs("listener");
  ASSERT_EQ(*listener_rc, 0) << "the Cyclone listener did not get " << kSamples << " samples\n"
                             << logs("listener") << logs("sim_core");

  const auto got = deckhand::sim_core::read_csv_columns((dir_ / "listener.out").string());
  const auto run = deckhand::sim_core::read_csv_columns(run_csv.string());
  auto col = [](const deckhand::sim_core::CsvColumns& t, const std::string& name) -> const std::vector<double>& {
    return t.column(name, "test");
  };
  const std::vector<double>& step = col(got, "step");
  ASSERT_EQ(step.size(), static_cast<std::size_t>(kSamples));

  // The stream itself: increasing steps, stamps on the frame grid, one vehicle, claw drive,
  // level deck, the weight on the wheels.
  const double dt = col(got, "frame_dt_s").front();
  EXPECT_EQ(dt, 1e-3);
  for (std::size_t i = 0; i < step.size(); ++i) {
    if (i > 0) {
      ASSERT_GT(step[i], step[i - 1]) << "samples out of order at row " << i;
    }
    EXPECT_NEAR(col(got, "sim_time_s")[i], step[i] * dt, 1e-9) << "row " << i;
    EXPECT_EQ(col(got, "frame_dt_s")[i], dt) << "row " << i;
    EXPECT_EQ(col(got, "vehicle_id")[i], std::stod(kVehicleId)) << "row " << i;
    EXPECT_EQ(col(got, "claw_drive")[i], 1.0) << "row " << i;  // case 3 drives the claw along a path
    EXPECT_EQ(col(got, "deck_roll_rad")[i], 0.0) << "row " << i;
    EXPECT_EQ(col(got, "deck_pitch_rad")[i], 0.0) << "row " << i;
    EXPECT_TRUE(col(got, "degraded")[i] == 0.0 || col(got, "degraded")[i] == 1.0) << "row " << i;
    const double fz = col(got, "fz_left_N")[i] + col(got, "fz_right_N")[i] + col(got, "fz_tail_N")[i];
    EXPECT_NEAR(fz, kWeightN, 0.01 * kWeightN) << "row " << i << " (step " << step[i] << ")";
  }
  // Best effort over loopback: a sample is lost only when a queue overflows, which a loaded
  // 2-core machine does now and then (5 % seen with two compilers running); the values that
  // arrive must be intact, which is what is checked below.
  const double span = step.back() - step.front() + 1.0;
  EXPECT_LE(span - static_cast<double>(step.size()), 0.2 * span)
      << "lost samples between steps " << step.front() << " and " << step.back();

  // Against the run's CSV at the same steps.
  std::map<long long, std::size_t> csv_row;  // step -> row
  const std::vector<double>& t_csv = col(run, "time_s");
  for (std::size_t r = 0; r < t_csv.size(); ++r) csv_row[std::llround(t_csv[r] / dt)] = r;
  int matched = 0;
  for (std::size_t i = 0; i < step.size(); ++i) {
    const long long k = std::llround(step[i]);
    const auto it = csv_row.find(k);
    if (it == csv_row.end()) {
      EXPECT_NE(k % kOutputEvery, 0) << "step " << k << " is an output step but not in the CSV";
      continue;
    }
    const std::size_t r = it->second;
    ++matched;
    SCOPED_TRACE("step " + std::to_string(k));
    EXPECT_EQ(col(got, "sim_time_s")[i], t_csv[r]);
    EXPECT_NEAR(col(got, "heading_rad")[i], col(run, "heading_deg")[r] * kPi / 180.0, 1e-12);
    EXPECT_NEAR(col(got, "yaw_rate_radps")[i], col(run, "yaw_rate_degps")[r] * kPi / 180.0, 1e-12);
    EXPECT_NEAR(col(got, "castor_rate_radps")[i], col(run, "castor_rate_degps")[r] * kPi / 180.0, 1e-12);
    // castor_deg is wrapped to (-180, 180]: compare the angle, not the number.
    EXPECT_NEAR(std::sin(col(got, "castor_rad")[i] - col(run, "castor_deg")[r] * kPi / 180.0), 0.0, 1e-12);
    EXPECT_EQ(col(got, "x_m")[i], col(run, "pos_x_m")[r]);
    EXPECT_EQ(col(got, "y_m")[i], col(run, "pos_y_m")[r]);
    EXPECT_EQ(col(got, "vx_mps")[i], col(run, "vel_x_mps")[r]);
    EXPECT_EQ(col(got, "vy_mps")[i], col(run, "vel_y_mps")[r]);
    EXPECT_EQ(col(got, "claw_x_m")[i], col(run, "claw_x_m")[r]);
    EXPECT_EQ(col(got, "claw_y_m")[i], col(run, "claw_y_m")[r]);
    EXPECT_EQ(col(got, "probe_fx_N")[i], col(run, "probe_fx_N")[r]);
    EXPECT_EQ(col(got, "probe_fy_N")[i], col(run, "probe_fy_N")[r]);
    EXPECT_EQ(col(got, "spin_left_radps")[i], col(run, "spin_left_radps")[r]);
    EXPECT_EQ(col(got, "spin_right_radps")[i], col(run, "spin_right_radps")[r]);
    EXPECT_EQ(col(got, "spin_tail_radps")[i], col(run, "spin_tail_radps")[r]);
    EXPECT_EQ(col(got, "fz_left_N")[i], col(run, "fz_left_N")[r]);
    EXPECT_EQ(col(got, "fz_right_N")[i], col(run, "fz_right_N")[r]);
    EXPECT_EQ(col(got, "fz_tail_N")[i], col(run, "fz_tail_N")[r]);
  }
  // Every output step inside the received span is matched unless its sample is one of the lost
  // ones (each lost sample can cost at most one match).
  const long long first = std::llround(step.front());
  const long long last = std::llround(step.back());
  const long long output_steps_in_span = last / kOutputEvery - (first + kOutputEvery - 1) / kOutputEvery + 1;
  const long long lost = std::llround(span) - static_cast<long long>(step.size());
  EXPECT_GE(matched, output_steps_in_span - lost)
      << "output steps in the received span: " << output_steps_in_span << ", lost samples: " << lost;
  EXPECT_GE(matched, 1) << "no listener sample falls on a CSV output step";
}

}  // namespace
