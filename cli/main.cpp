// deckhand: the command-line front end. Each subcommand family lives in its own file and
// registers itself here; the libraries do the work. Every failure ends here and becomes
// an exit code (cli_errors.hpp) with a message naming the place; the text of an internal
// (standard-library) exception is not shown (set DECKHAND_DEBUG=1 to see it).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <typeinfo>

#include "cli/cli_errors.hpp"
#include "cli/commands.hpp"
#include "deckhand/config/yaml_reader.hpp"
#include "deckhand/tire_fit/rig_data.hpp"
#include "deckhand/workbench/measurement.hpp"

namespace {

int internal_error(const char* kind, const std::exception* e) {
  std::cerr << "deckhand: internal error (" << kind << "): the command stopped and wrote nothing; please report the "
               "command line and its input files\n";
  if (e != nullptr && std::getenv("DECKHAND_DEBUG") != nullptr) std::cerr << "deckhand: debug: " << e->what() << "\n";
  return deckhand::cli::kExitInternal;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace deckhand;
  CLI::App app{"Deckhand: helicopter-on-ship-deck simulator and tire-model workbench"};
  app.footer("Exit codes: 0 success; 1 input refused (the message names file, line and key, or the option); 2 the\n"
             "result must not be trusted (failed fit, stopped run, too few samples): nothing written; 3 internal\n"
             "error or out of memory; 105-115 command-line syntax.");
  app.require_subcommand(1);
  app.set_version_flag("--version", "deckhand 0.1.0");
  cli::add_tire_commands(app);
  cli::add_run_command(app);
  cli::add_workbench_commands(app);
  cli::add_launch_command(app);
  cli::add_station_command(app);
  cli::add_mcap_commands(app);
  cli::add_control_command(app);
  cli::add_record_command(app);
  cli::add_replay_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const cli::NotTrustworthy& e) {
    std::cerr << "deckhand: error: " << e.what() << "\n";
    return cli::kExitNotTrustworthy;
  } catch (const config::ConfigError& e) {
    std::cerr << "deckhand: error: " << e.what() << "\n";
    return cli::kExitInputRefused;
  } catch (const workbench::MeasurementError& e) {
    std::cerr << "deckhand: error: " << e.what() << "\n";
    return cli::kExitInputRefused;
  } catch (const tire_fit::RigDataError& e) {
    std::cerr << "deckhand: error: " << e.what() << "\n";
    return cli::kExitInputRefused;
  } catch (const std::bad_alloc&) {
    std::cerr << "deckhand: error: out of memory: the inputs ask for more than this machine has (a long duration at a "
                 "high rate, a very large file?); nothing written\n";
    return cli::kExitInternal;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "deckhand: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return cli::kExitInputRefused;
  } catch (const std::length_error& e) {
    return internal_error("length_error", &e);
  } catch (const std::out_of_range& e) {
    return internal_error("out_of_range", &e);
  } catch (const std::invalid_argument& e) {
    // The project's own refusals (their messages name the option or the file).
    std::cerr << "deckhand: error: " << e.what() << "\n";
    return cli::kExitInputRefused;
  } catch (const std::logic_error& e) {
    return internal_error("logic_error", &e);
  } catch (const std::runtime_error& e) {
    std::cerr << "deckhand: error: " << e.what() << "\n";
    return cli::kExitInputRefused;
  } catch (const std::exception& e) {
    return internal_error(typeid(e).name(), &e);
  } catch (...) {
    return internal_error("unknown exception", nullptr);
  }
  return 0;
}
