// Shared pieces of the fuzz targets (libFuzzer entry point LLVMFuzzerTestOneInput).
//
// What counts as a finding, beyond what the sanitizers and libFuzzer catch themselves
// (crashes, ASan/UBSan reports, hangs, memory blow-ups): an exception other than the typed
// file errors a reader promises (config::ConfigError, workbench::MeasurementError,
// tire_fit::RigDataError) - those reach the user as "internal error" - and a reader that
// accepts the input but returns a value breaking its own contract (a NaN coefficient, a
// time column not increasing, a cell outside its plausible range). Findings abort with a
// message, so that libFuzzer saves the input.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <typeinfo>

#include "deckhand/config/yaml_reader.hpp"

namespace deckhand::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "deckhand fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) finding("contract broken: " + what);
}

// A file holding `data` (for readers that take a path), in a per-process folder.
inline std::string temp_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("deckhand-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                             static_cast<std::streamsize>(size));
  return p.string();
}

// Runs `body`; the typed errors `Allowed...` are the reader refusing the input (fine),
// anything else is a finding.
template <class... Allowed, class Body>
void expect_only(Body&& body) {
  try {
    body();
  } catch (const config::ConfigError&) {
  } catch (const std::bad_alloc&) {
    finding("std::bad_alloc (an input made the reader allocate without bound)");
  } catch (const std::exception& e) {
    bool allowed = false;
    ((allowed = allowed || dynamic_cast<const Allowed*>(&e) != nullptr), ...);
    if (!allowed) finding(std::string("unexpected exception ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    finding("unknown exception");
  }
}

}  // namespace deckhand::fuzz
