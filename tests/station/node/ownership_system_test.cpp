// The station replaces the RSD controller while it holds control (exclusive ownership of
// RsdCommand, docs/dds_contract.md "Who commands"): real processes on loopback + SHM, DDS
// domains 87 and 88 (of the station's 80..99). sim_core (real time, --external-rsd),
// tire_service, the station, and a controller of the base strength: tests/security's
// rsd_injector, which writes RsdCommand with rsd_controller's writer (Writer<RsdCommand>, the
// default deckhand_command_writer profile: same QoS, same strength) but a constant command
// (vx +0.3 m/s), so that whose command sim_core obeys shows in the carriage's velocity
// (RsdState): the station drives vx -0.3 m/s. The test's own reader of RsdCommand has
// sim_core's QoS. The browser's part is a WebSocket client speaking the page's protocol.
#include <gtest/gtest.h>
#include <signal.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include "../../recorder/support/recording_support.hpp"
#include "deckhand/dds/reader.hpp"

namespace deckhand::testing {
namespace {

namespace net = boost::asio;
namespace websocket = boost::beast::websocket;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// The page's side of the station's WebSocket (station/README.md "Protocol").
class StationClient {
 public:
  explicit StationClient(int port) : ws_(ioc_) {
    net::ip::tcp::resolver resolver(ioc_);
    net::connect(ws_.next_layer(), resolver.resolve("127.0.0.1", std::to_string(port)));
    ws_.handshake("127.0.0.1:" + std::to_string(port), "/ws");
  }
  void send(const json& j) { ws_.write(net::buffer(j.dump())); }
  // The next display frame ({"type":"state"}), other messages kept in `messages`.
  json next_state() {
    for (;;) {
      boost::beast::flat_buffer b;
      ws_.read(b);
      json j = json::parse(boost::beast::buffers_to_string(b.data()));
      if (j.value("type", "") == "state") return j;
      messages.push_back(j.dump());
    }
  }
  std::vector<std::string> messages;

 private:
  net::io_context ioc_;
  websocket::stream<net::ip::tcp::socket> ws_;
};

// What the test watches: the carriage (sim_core's RsdState) and the RsdCommand stream a
// reader of sim_core's QoS takes (counted by source since the last reset()).
class Watch {
 public:
  explicit Watch(std::uint32_t domain) : participant_(options(domain)), states_(participant_), commands_(participant_) {}
  void drain() {
    msg::RsdState s;
    while (states_.take_next(s)) {
      if (s.vehicle_id() != 1) continue;
      vx_.push_back(s.carriage_vx_mps());
      last_vx = s.carriage_vx_mps();
    }
    msg::RsdCommand c;
    while (commands_.take_next(c)) {
      if (c.vehicle_id() == 1) ++sources[c.source().c_str()];
      last_source = c.source().c_str();
    }
  }
  void reset() {
    drain();
    vx_.clear();
    sources.clear();
  }
  // The share of carriage velocities since reset() with this sign (beyond 0.05 m/s).
  double share(int sign) const {
    if (vx_.empty()) return 0.0;
    std::size_t n = 0;
    for (double v : vx_) n += (sign > 0 ? v > 0.05 : v < -0.05) ? 1u : 0u;
    return static_cast<double>(n) / static_cast<double>(vx_.size());
  }
  int count(const std::string& source) const { return sources.count(source) ? sources.at(source) : 0; }
  double last_vx = 0.0;
  std::string last_source;
  std::map<std::string, int> sources;

 private:
  static dds::ParticipantOptions options(std::uint32_t domain) {
    dds::ParticipantOptions o;
    o.name = "ownership_watch";
    o.domain_id = domain;
    return o;
  }
  dds::Participant participant_;
  dds::Reader<msg::RsdState> states_;
  dds::Reader<msg::RsdCommand> commands_;  // deckhand_command_reader: sim_core's QoS
  std::vector<double> vx_;
};

// Polls `done` (after `step`) every ~10 ms until it holds or `timeout` passes.
bool until(const std::function<bool()>& done, std::chrono::seconds timeout, const std::function<void()>& step = {}) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    if (step) step();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

class StationOwnership : public RecorderSystemTest {
 protected:
  std::uint32_t domain_base() const override { return 87; }
  std::uint32_t domain_count() const override { return 1; }

  // tire_service, sim_core, the base-strength controller and the station; the station's port.
  int start_system() {
    const std::string sc = scenario("case3_straighten");
    start("tire_service", {"--scenario", sc, "--quiet"});
    start("sim_core", {sc, "--mode", "realtime", "--external-rsd", "--duration", "300", "--quiet", "--no-realtime-priority"});
    set_.start(launch::ProcessSpec{"rsd_injector", RSD_INJECTOR_EXE,
                                   {"--duration", "300", "--vx", "0.3", "--follow-state"}, env(), path("injector.log"),
                                   "stdout"});
    station_ = start("station", {sc, "--port", "0", "--port-file", path("port"), "--score-dir", path("scores"),
                                 "--display-hz", "30"});
    if (!wait_for_file(path("port"), std::chrono::seconds(60))) return 0;
    return std::stoi(read_file(path("port")));
  }
  // Drives like the page while a key is held: a drive message per display frame (~30 Hz).
  json drive(StationClient& c, double vx) {
    c.send({{"type", "drive"}, {"vx_mps", vx}, {"vy_mps", 0.0}, {"tail_wheel_lock", false}});
    return c.next_state();
  }
  std::string logs() { return read_file(path("injector.log")) + "\n--- sim_core:\n" + log_of("sim_core", 2); }
  pid_t station_ = -1;
};

class StationKilledOwnership : public StationOwnership {
 protected:
  std::uint32_t domain_base() const override { return 88; }
};

// (2) + (4): the station takes control: sim_core obeys the station's commands, not the
// controller's, the page shows the station as the carriage's commander, and the recorder
// records the station's stream; release hands control back to the controller.
TEST_F(StationOwnership, StationTakesControlFromTheControllerAndReleaseHandsItBack) {
  const pid_t rec = start_recorder("record", path("rec.mcap"), {"--topics", "RsdCommand"});
  const int port = start_system();
  ASSERT_GT(port, 0) << log_of("station", 3);
  Watch watch(domain_);
  // The controller commands: the carriage moves forward.
  // (The watch's own command reader may match after sim_core's: wait for a command too.)
  ASSERT_TRUE(until([&] { return watch.last_vx > 0.1 && !watch.last_source.empty(); }, std::chrono::seconds(90),
                    [&] { watch.drain(); }))
      << "the carriage never followed the controller\n" << logs();
  EXPECT_EQ(watch.last_source, "rsd_injector");

  StationClient page(port);
  page.send({{"type", "take_control"}, {"name", "trainee"}});
  json frame;
  ASSERT_TRUE(until([&] { return watch.last_vx < -0.1; }, std::chrono::seconds(30), [&] {
    frame = drive(page, -0.3);
    watch.drain();
  })) << "the carriage never followed the station\n" << log_of("station", 3);
  // Held for 1.5 s: the carriage goes the station's way; the RsdCommand stream sim_core's
  // QoS takes is the station's (shared ownership would interleave the controller's 1 kHz
  // with the station's 100 Hz: ten to one the other way); the page says who commands.
  watch.reset();
  bool page_shows_station = false;
  const auto held_until = Clock::now() + std::chrono::milliseconds(1500);
  while (Clock::now() < held_until) {
    frame = drive(page, -0.3);
    watch.drain();
    const json& owner = frame["control"]["carriage_owner"];
    if (owner.is_object() && owner["source"] == "station" && owner["this_station"] == true) page_shows_station = true;
  }
  EXPECT_GT(watch.share(-1), 0.9) << "carriage velocities: " << watch.share(+1) << " forward";
  EXPECT_GT(watch.count("station"), 50);
  EXPECT_GT(watch.count("station"), watch.count("rsd_injector"))
      << "station " << watch.count("station") << ", controller " << watch.count("rsd_injector");
  EXPECT_TRUE(page_shows_station) << frame.dump();

  page.send({{"type", "release_control"}});
  ASSERT_TRUE(until([&] { return watch.last_vx > 0.1; }, std::chrono::seconds(30), [&] {
    frame = page.next_state();
    watch.drain();
  })) << "control did not come back to the controller\n" << log_of("station", 3);
  ASSERT_TRUE(until([&] { return frame["control"]["carriage_owner"].is_object() &&
                                 frame["control"]["carriage_owner"]["source"] == "rsd_injector"; },
                    std::chrono::seconds(10), [&] { frame = page.next_state(); }))
      << frame.dump();
  watch.reset();
  until([] { return false; }, std::chrono::seconds(1), [&] { watch.drain(); });
  EXPECT_EQ(watch.count("station"), 0);
  EXPECT_GT(watch.count("rsd_injector"), 100);
  EXPECT_GT(watch.share(+1), 0.9);

  // The recorder (EXCLUSIVE, no deadline) recorded the owner's stream: the controller's
  // commands, the station's while it held control, then the controller's again.
  const std::string report = stop_recorder(rec, "record");
  const auto r = mcap::McapReader::open(path("rec.mcap"));
  std::vector<std::string> sources;
  for (const auto& m : recorded(r, "deckhand/RsdCommand")) {
    msg::RsdCommand c;
    ASSERT_TRUE(record::decode_cdr(m.bytes.data(), m.bytes.size(), c));
    sources.emplace_back(c.source().c_str());
  }
  const auto first = std::find(sources.begin(), sources.end(), "station");
  const auto last = std::find(sources.rbegin(), sources.rend(), "station").base();
  ASSERT_NE(first, sources.end()) << "no station command recorded\n" << report;
  const long inside_station = std::count(first, last, std::string("station"));
  const long inside_other = std::count(first, last, std::string("rsd_injector"));
  EXPECT_GT(std::count(sources.begin(), first, std::string("rsd_injector")), 100) << report;
  EXPECT_GT(std::count(last, sources.end(), std::string("rsd_injector")), 100) << report;
  EXPECT_GT(inside_station, 100) << report;
  // While the station held control the recorder took its stream (a controller sample there
  // only if the station's liveliness lapsed on a loaded machine).
  EXPECT_LT(inside_other * 10, inside_station) << "controller " << inside_other << " vs station " << inside_station;
}

// (3): the station holding control is killed (SIGKILL): the controller's commands are taken
// again, by sim_core's QoS (20 ms deadline: the silent owner is skipped) and by the
// recorder's (the same deadline; Fast DDS 2.9.1 keeps a dead AUTOMATIC writer alive while
// another lives, so the 300 ms lease would not). Bound 2 s for a loaded machine.
TEST_F(StationKilledOwnership, KilledStationHandsControlBackAfterTheCommandDeadline) {
  const int port = start_system();
  ASSERT_GT(port, 0) << log_of("station", 3);
  Watch watch(domain_);
  dds::ParticipantOptions po;
  po.name = "ownership_recorder_qos";
  po.domain_id = domain_;
  dds::Participant rp(po);
  dds::Reader<msg::RsdCommand> recorder_qos(rp, dds::kRecorderReaderProfile);
  ASSERT_TRUE(until([&] { return watch.last_vx > 0.1; }, std::chrono::seconds(90), [&] { watch.drain(); })) << logs();
  {
    StationClient page(port);
    page.send({{"type", "take_control"}, {"name", "trainee"}});
    ASSERT_TRUE(until([&] { return watch.last_vx < -0.1; }, std::chrono::seconds(30), [&] {
      drive(page, -0.3);
      watch.drain();
    })) << log_of("station", 3);
    // The recorder-QoS reader has the station's stream too.
    msg::RsdCommand c;
    std::string rec_source;
    ASSERT_TRUE(until([&] { return rec_source == "station"; }, std::chrono::seconds(10), [&] {
      drive(page, -0.3);
      while (recorder_qos.take_next(c)) rec_source = c.source().c_str();
    }));
    set_.signal(station_, SIGKILL);
  }
  const auto killed = Clock::now();
  double core_qos_s = -1.0, recorder_qos_s = -1.0;
  msg::RsdCommand c;
  watch.reset();
  ASSERT_TRUE(until([&] { return core_qos_s >= 0.0 && recorder_qos_s >= 0.0; }, std::chrono::seconds(10), [&] {
    watch.drain();
    const double t = std::chrono::duration<double>(Clock::now() - killed).count();
    if (core_qos_s < 0.0 && watch.count("rsd_injector") > 0) core_qos_s = t;
    while (recorder_qos.take_next(c)) {
      if (recorder_qos_s < 0.0 && std::string(c.source().c_str()) == "rsd_injector") recorder_qos_s = t;
    }
  })) << "after the kill: sim_core's QoS " << core_qos_s << " s, the recorder's " << recorder_qos_s << " s";
  std::cout << "station killed: the controller's commands taken again after " << core_qos_s
            << " s (sim_core's QoS), " << recorder_qos_s << " s (the recorder's QoS)\n";
  // Both readers: their 20 ms deadline. 2 s leaves room for a loaded machine and stays below
  // the 3 s participant lease (what a reader without a deadline waits for here).
  EXPECT_LT(core_qos_s, 2.0);
  EXPECT_LT(recorder_qos_s, 2.0);
  // And sim_core obeys it: the carriage goes forward again.
  ASSERT_TRUE(until([&] { return watch.last_vx > 0.1; }, std::chrono::seconds(20), [&] { watch.drain(); }))
      << logs();
}

}  // namespace
}  // namespace deckhand::testing
