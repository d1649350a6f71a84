// The station in a real browser (issue 12): sim_core (external RSD), tire_service and a
// station that requires its token (the trainee's page has it) in a DDS domain of this test's own
// (90..99; the ownership tests have 84..89), then station_browser_test.mjs drives Debian's chromium headless through the page:
// no console errors, live updates, a key press moves the claw in the simulation and releasing
// it holds, the emergency stop stops the carriage, a wet-deck injection changes the deck mu
// sim_core reports, a bad command is refused, the run is scored and saved, a page without the
// token is refused commands; a recording of the run (`deckhand record`, the
// first --record-s seconds) replays in the same view (seek, play, rate) and a window of it
// exported from the page is read by `deckhand compare`. Screenshots in STATION_ARTEFACTS_DIR. Every
// process is stopped and its shared-memory files removed in TearDown (ProcessSet).
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "system_fixture.hpp"

namespace deckhand::testing {
namespace {

class StationBrowser : public SystemTest {
 protected:
  std::uint32_t domain_base() const override { return 90; }
  std::uint32_t domain_count() const override { return 10; }
};

bool on_path(const std::string& exe) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (::access((std::filesystem::path(dir) / exe).c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::string find_chromium() {
  if (const char* c = std::getenv("DECKHAND_CHROMIUM")) return c;
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (::access(p, X_OK) == 0) return p;
  }
  return {};
}

// The port a station wrote to its --port-file (waits for it).
int wait_port(const std::string& file, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    std::ifstream in(file);
    int port = 0;
    if (in >> port && port > 0) return port;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return -1;
}

// The `deckhand` command line (record, compare), logs <name>.log.
pid_t start_cli(launch::ProcessSet& set, const std::map<std::string, std::string>& env, const std::string& log,
                std::vector<std::string> args) {
  return set.start(launch::ProcessSpec{"deckhand", DECKHAND_CLI, std::move(args), env, log, "stdout"});
}

TEST_F(StationBrowser, TraineeAndInstructorDriveTheSimulationFromChromium) {
  const std::string chromium = find_chromium();
  if (!on_path("node")) GTEST_SKIP() << "SKIPPED: Node.js (node) is not installed (Debian: nodejs, npm)";
  if (chromium.empty()) GTEST_SKIP() << "SKIPPED: chromium is not installed (Debian: chromium; scripts/setup-debian.sh)";
  if (!std::filesystem::exists(std::string(STATION_JS_DIR) + "/node_modules/puppeteer-core")) {
    GTEST_SKIP() << "SKIPPED: puppeteer-core is not installed: run tests/station/browser/install.sh";
  }
  const std::string sc = scenario("case3_straighten");
  const std::string artefacts = STATION_ARTEFACTS_DIR;
  std::filesystem::remove_all(artefacts);
  std::filesystem::create_directories(artefacts);

  start("tire_service", {"--scenario", sc, "--quiet"});
  // The recorder joins first (sim_core waits for its readers: nothing of the start is lost).
  const std::string recordings = path("recordings");
  std::filesystem::create_directories(recordings);
  const pid_t recorder = start_cli(set_, env(), path("record.log"), {"record", "--out", recordings + "/live.mcap", "--duration", "20", "--scenario", sc,
                                            "--topics", "VehicleState,RsdState,TireForces,Health,RsdCommand", "--quiet"});
  // The replay domain: another of this test's 90..99.
  const std::string replay_domain = std::to_string(90 + (domain_ - 90 + 5) % 10);
  const pid_t core = start("sim_core", {sc, "--mode", "realtime", "--external-rsd", "--duration", "300", "--quiet",
                                        "--no-realtime-priority", "--extra-readers", "1"});
  // One station (each costs a third of a core reading the 1 kHz topics): it requires its token,
  // which the trainee's page has; a second page without it may only watch.
  start("station", {sc, "--port", "0", "--port-file", path("port1"), "--score-dir", path("scores"), "--display-hz", "30",
                    "--recordings-dir", recordings, "--replay-domain", replay_domain, "--export-dir", path("exports"),
                    "--require-token"});
  const int port1 = wait_port(path("port1"), std::chrono::seconds(60));
  ASSERT_GT(port1, 0) << log_of("station", 3);
  const std::string station_log = log_of("station", 3);
  const auto at = station_log.find("?token=");
  ASSERT_NE(at, std::string::npos) << "the station printed no token:\n" << station_log;
  const std::string token = station_log.substr(at + 7, station_log.find_first_of(" \n", at + 7) - (at + 7));

  launch::ProcessSpec js{"node",
                         "/usr/bin/env",
                         {"node", std::string(STATION_JS_DIR) + "/station_browser_test.mjs", "--port",
                          std::to_string(port1), "--token", token, "--chromium", chromium,
                          "--artefacts", artefacts, "--scores", path("scores"), "--recording", "live.mcap"},
                         env(),
                         path("node.log"),
                         "stdout"};
  const pid_t node = set_.start(js);
  const launch::ProcessExit e = finish(node, std::chrono::seconds(320));  // ~1 min idle, 2.5 min at load 30, > 220 s at load 48
  const std::string out = read_file(path("node.log"));
  std::cout << out;
  EXPECT_TRUE(e.ok()) << "browser test failed:\n" << out << "\nstation log:\n" << log_of("station", 3);
  EXPECT_TRUE(set_.running(core)) << "sim_core ended early:\n" << log_of("sim_core", 2);
  for (const char* shot : {"live_view.png", "after_move.png", "wet_deck.png", "score.png", "replay_view.png"}) {
    EXPECT_TRUE(std::filesystem::exists(artefacts + "/" + shot)) << shot;
  }
  EXPECT_TRUE(finish(recorder, std::chrono::seconds(5)).ok()) << read_file(path("record.log"));
  // The exported window goes into the workbench as a measurement.
  std::string csv = read_file(artefacts + "/exported_csv.txt");
  while (!csv.empty() && (csv.back() == '\n' || csv.back() == ' ')) csv.pop_back();
  ASSERT_FALSE(csv.empty()) << "the page exported no window";
  const pid_t compare = start_cli(set_, env(), path("compare.log"), {"compare", csv});
  const launch::ProcessExit ce = finish(compare, std::chrono::seconds(90));
  const std::string compare_log = read_file(path("compare.log"));
  std::cout << compare_log;
  EXPECT_TRUE(ce.ok()) << "deckhand compare refused the exported window:\n" << compare_log;
}

}  // namespace
}  // namespace deckhand::testing
