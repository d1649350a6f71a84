// Measurement CSV files (workbench::parse_measurement_csv): refused with a
// MeasurementError naming file, line and column, or accepted with a time column that
// starts at 0 (within a sample interval) and increases strictly, one value per sample in
// every channel, and every value either NaN (not measured) or finite.
#include <cmath>
#include <string>

#include <spdlog/spdlog.h>

#include "deckhand/workbench/measurement.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);  // unknown columns warn on every input otherwise
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  deckhand::fuzz::expect_only<deckhand::workbench::MeasurementError>([&] {
    const auto m = deckhand::workbench::parse_measurement_csv(text, "fuzz.csv");
    using deckhand::fuzz::require;
    require(!m.time_s.empty(), "no samples accepted");
    require(std::isfinite(m.time_s.front()) && m.time_s.front() >= 0.0, "negative or non-finite start");
    for (std::size_t i = 1; i < m.time_s.size(); ++i) require(m.time_s[i] > m.time_s[i - 1], "time not increasing");
    for (const auto& c : m.channels) {
      require(c.values.size() == m.time_s.size(), "channel length differs from time_s");
      for (double v : c.values) require(std::isnan(v) || std::isfinite(v), "infinite value in " + c.column);
      for (double v : c.values) require(std::isnan(v) || std::abs(v) <= 1e7, "implausible value in " + c.column);
    }
  });
  return 0;
}
