// The station in a real browser (issue 12): sim_core (external RSD), tire_service and two
// stations (one on loopback, one that requires its token) in a DDS domain of this test's own
// (80..99), then station_browser_test.mjs drives Debian's chromium headless through the page:
// no console errors, live updates, a key press moves the claw in the simulation and releasing
// it holds, the emergency stop stops the carriage, a wet-deck injection changes the deck mu
// sim_core reports, a bad command is refused, the run is scored and saved, a station bound
// with a token refuses commands without it. Screenshots in STATION_ARTEFACTS_DIR. Every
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
  std::uint32_t domain_base() const override { return 80; }
  std::uint32_t domain_count() const override { return 20; }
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
  const pid_t core = start("sim_core", {sc, "--mode", "realtime", "--external-rsd", "--duration", "300", "--quiet",
                                        "--no-realtime-priority"});
  start("station", {sc, "--port", "0", "--port-file", path("port1"), "--score-dir", path("scores"), "--display-hz", "30"});
  start("station", {sc, "--port", "0", "--port-file", path("port2"), "--score-dir", path("scores2"), "--require-token"});
  const int port1 = wait_port(path("port1"), std::chrono::seconds(20));
  const int port2 = wait_port(path("port2"), std::chrono::seconds(20));
  ASSERT_GT(port1, 0) << log_of("station", 3);
  ASSERT_GT(port2, 0) << log_of("station", 4);

  launch::ProcessSpec js{"node",
                         "/usr/bin/env",
                         {"node", std::string(STATION_JS_DIR) + "/station_browser_test.mjs", "--port",
                          std::to_string(port1), "--token-port", std::to_string(port2), "--chromium", chromium,
                          "--artefacts", artefacts, "--scores", path("scores")},
                         env(),
                         path("node.log"),
                         "stdout"};
  const pid_t node = set_.start(js);
  const launch::ProcessExit e = finish(node, std::chrono::seconds(170));
  const std::string out = read_file(path("node.log"));
  std::cout << out;
  EXPECT_TRUE(e.ok()) << "browser test failed:\n" << out << "\nstation log:\n" << log_of("station", 3);
  EXPECT_TRUE(set_.running(core)) << "sim_core ended early:\n" << log_of("sim_core", 2);
  for (const char* shot : {"live_view.png", "after_move.png", "wet_deck.png", "score.png"}) {
    EXPECT_TRUE(std::filesystem::exists(artefacts + "/" + shot)) << shot;
  }
}

}  // namespace
}  // namespace deckhand::testing
