// `deckhand control`: SimControl commands to a running sim_core from the shell (an instructor's
// or a script's view of docs/dds_contract.md "SimControl"):
//   deckhand control start | pause | reset
//   deckhand control load <scenario>          (a .yaml file in sim_core's --scenario-dir)
//   deckhand control set <parameter> <value>  (deck_mu, ship_motion_scale)
//   deckhand control fault <fault> [value]    (value 0 clears; default 1)
//   deckhand control list                     (the parameters and faults with their ranges)
// Waits for the core's SimControl reader, writes one RELIABLE sample and waits until every
// matched reader acknowledged it; exit code 1 when no reader was found or nothing was acknowledged.
#include <chrono>
#include <iostream>
#include <string>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/writer.hpp"
#include "deckhand/sim_core/node/sim_commands.hpp"

namespace deckhand::cli {
namespace {

// After the first reader matched, others (a controller, a recorder) get this long to match too.
constexpr auto kSettle = std::chrono::milliseconds(300);

struct ControlArgs {
  std::string action;
  std::string name;
  std::string value_text;
  double value = 1.0;
  std::uint32_t vehicle_id = 1;
  std::string profile = dds::kLocalProfile;
  double timeout_s = 5.0;
};

void list_catalogue() {
  std::cout << "parameters (deckhand control set NAME VALUE):\n";
  for (const auto& p : sim_core::node::settable_parameters()) {
    std::cout << "  " << p.name << "  [" << p.min << ", " << p.max << "]  " << p.what << "\n";
  }
  std::cout << "faults (deckhand control fault NAME [VALUE]; 0 clears):\n";
  for (const auto& f : sim_core::node::injectable_faults()) std::cout << "  " << f.name << "  " << f.what << "\n";
  std::cout << "deckhand replay (start, pause, reset act on it too) and deckhand record (docs/dds_contract.md;\n"
               "send to --vehicle-id 0):\n"
               "  replay_rate  (0, 1000]  replay speed factor\n"
               "  replay_seek_s  [0, ...)  replay position, s after the first message\n"
               "  replay_step  1 .. 10000  while paused: publish the next N messages\n"
               "  recorder_pause  1 / 0  pause / resume the recording\n"
               "  recorder_event  -  mark an event (writes the event window)\n";
}

int send(const ControlArgs& a) {
  using msg::SimCommand;
  msg::SimControl c;
  c.vehicle_id(a.vehicle_id);
  c.sequence_number(static_cast<unsigned long long>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count()));
  if (a.action == "start") c.command(SimCommand::START);
  if (a.action == "pause") c.command(SimCommand::PAUSE);
  if (a.action == "reset") c.command(SimCommand::RESET);
  if (a.action == "load") c.command(SimCommand::LOAD_SCENARIO);
  if (a.action == "set") c.command(SimCommand::SET_PARAMETER);
  if (a.action == "fault") c.command(SimCommand::INJECT_FAULT);
  if (a.name.size() > 256) throw std::invalid_argument(a.action + ": the name is longer than 256 characters");
  c.argument(a.name);
  c.value(a.value);

  dds::ParticipantOptions po;
  po.name = "deckhand_control";
  po.profile = a.profile;
  dds::Participant participant(po);
  dds::Writer<msg::SimControl> writer(participant);
  const auto timeout = std::chrono::milliseconds(static_cast<long>(a.timeout_s * 1000.0));
  if (!writer.wait_for_readers(1, timeout)) {
    std::cerr << "deckhand control: no sim_core reads SimControl (domain $DECKHAND_DOMAIN_ID, profile " << a.profile
              << ") within " << a.timeout_s << " s\n";
    return 1;
  }
  std::this_thread::sleep_for(kSettle);
  if (!writer.write(c)) {
    std::cerr << "deckhand control: the SimControl sample was not accepted by DDS\n";
    return 1;
  }
  const auto secs = static_cast<std::int32_t>(a.timeout_s);
  const auto nanos = static_cast<std::uint32_t>((a.timeout_s - secs) * 1e9);
  if (writer.native()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(secs, nanos)) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    std::cerr << "deckhand control: not acknowledged by every reader within " << a.timeout_s << " s\n";
    return 1;
  }
  std::cout << "sent " << a.action << (a.name.empty() ? "" : " " + a.name)
            << (a.action == "set" || a.action == "fault" ? " " + std::to_string(a.value) : "") << " to vehicle "
            << a.vehicle_id << " (" << writer.matched_readers() << " readers)\n";
  return 0;
}

}  // namespace

void add_control_command(CLI::App& app) {
  auto args = std::make_shared<ControlArgs>();
  CLI::App* cmd = app.add_subcommand("control", "Send a SimControl command to a running sim_core");
  cmd->add_option("action", args->action, "start | pause | reset | load | set | fault | list")
      ->required()
      ->check(CLI::IsMember({"start", "pause", "reset", "load", "set", "fault", "list"}));
  cmd->add_option("name", args->name, "load: scenario file name; set: parameter; fault: fault name");
  cmd->add_option("value", args->value_text, "set: the value; fault: 0 clears, otherwise injects (default 1)");
  cmd->add_option("--vehicle-id", args->vehicle_id, "Vehicle id (the DDS key)");
  cmd->add_option("--dds-profile", args->profile, "Participant profile");
  cmd->add_option("--timeout", args->timeout_s, "Wait this long for the core and its acknowledgement, s")
      ->check(CLI::Range(0.1, 600.0));
  cmd->callback([args] {
    if (args->action == "list") {
      list_catalogue();
      return;
    }
    const bool named = args->action == "load" || args->action == "set" || args->action == "fault";
    if (named && args->name.empty()) throw CLI::ValidationError("name", args->action + " needs a name");
    if (!named && !args->name.empty()) throw CLI::ValidationError("name", args->action + " takes no name");
    if (args->action == "set" && args->value_text.empty()) throw CLI::ValidationError("value", "set needs a value");
    if (!args->value_text.empty()) {
      if (args->action != "set" && args->action != "fault") {
        throw CLI::ValidationError("value", args->action + " takes no value");
      }
      args->value = parse_option_number(args->value_text, "value");
    }
    const int rc = send(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace deckhand::cli
