// Reading time of the input files against their length (issue 9: the readers must be
// linear). Each benchmark builds a synthetic file of N rows (lines) in memory once and
// parses it: a measurement CSV (11 columns as the shipped deck trial, a 100 Hz input row
// and a 25 Hz output row pattern), a rig CSV (the tire-sweep columns) and a .tir file with
// N extra keys in one section (and one with many sections). Reported per row; the complexity fit (oN, oNSquared) tells
// linear from quadratic. Run: build/bench/reader_bench --benchmark_filter=Measurement
#include <benchmark/benchmark.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "deckhand/tire_fit/rig_data.hpp"
#include "deckhand/tire_io/tir_reader.hpp"
#include "deckhand/workbench/measurement.hpp"

namespace {

std::string measurement_text(long rows) {
  std::string s = "# reader benchmark\n"
                  "time_s,claw_x_m,claw_y_m,deck_roll_deg,deck_pitch_deg,probe_fx_N,probe_fy_N,heading_deg,"
                  "castor_deg,pos_x_m,pos_y_m\n";
  char line[256];
  for (long i = 0; i < rows; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    if (i % 4 == 0) {
      std::snprintf(line, sizeof line, "%.17g,%.6g,%.6g,0,0,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t, 1e-3 * t, 2e-3 * t,
                    100.0 + t, -36.0 - t, 0.02 * t, -0.025 * t, 0.3 + 1e-4 * t, 1e-5 * t);
    } else {
      std::snprintf(line, sizeof line, "%.17g,%.6g,%.6g,0,0,,,,,,\n", t, 1e-3 * t, 2e-3 * t);
    }
    s += line;
  }
  return s;
}

std::string rig_text(long rows) {
  std::string s = "alpha_deg,kappa,gamma_deg,phi_per_m,fz_N,fx_N,fy_N,mz_Nm\n";
  char line[160];
  for (long i = 0; i < rows; ++i) {
    std::snprintf(line, sizeof line, "%.6g,0,0,0,%.6g,,%.9g,%.9g\n", -15.0 + 30.0 * static_cast<double>(i % 31) / 30.0,
                  1561.0 + static_cast<double>(i % 3) * 500.0, 100.0 * static_cast<double>(i % 31), 1.0);
    s += line;
  }
  return s;
}

std::string tir_text(long lines) {
  std::string s = "[UNITS]\nLENGTH = 'meter'\n[DECKHAND]\n";
  for (long i = 0; i < lines; ++i) s += "EXTRA_KEY_" + std::to_string(i) + " = " + std::to_string(i) + "\n";
  return s;
}

void BM_MeasurementCsv(benchmark::State& state) {
  const std::string text = measurement_text(state.range(0));
  for (auto _ : state) {
    auto m = deckhand::workbench::parse_measurement_csv(text, "bench.csv");
    benchmark::DoNotOptimize(m.time_s.data());
  }
  state.SetComplexityN(state.range(0));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<long>(text.size()));
}
BENCHMARK(BM_MeasurementCsv)->Arg(200000)->Arg(500000)->Arg(2000000)->Unit(benchmark::kMillisecond)->Complexity();

void BM_RigCsv(benchmark::State& state) {
  const std::string text = rig_text(state.range(0));
  for (auto _ : state) {
    std::istringstream in(text);
    auto d = deckhand::tire_fit::parse_rig_csv(in, "bench_rig.csv");
    benchmark::DoNotOptimize(d.points.data());
  }
  state.SetComplexityN(state.range(0));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RigCsv)->Arg(200000)->Arg(500000)->Arg(2000000)->Unit(benchmark::kMillisecond)->Complexity();

void BM_TirFile(benchmark::State& state) {
  const std::string text = tir_text(state.range(0));
  for (auto _ : state) {
    auto f = deckhand::tire_io::TirFile::parse(text, "bench.tir");
    benchmark::DoNotOptimize(f.sections().data());
  }
  state.SetComplexityN(state.range(0));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_TirFile)->Arg(50000)->Arg(200000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity();

// N/2 keys in one section, then N/2 empty sections: the per-section duplicate check must
// restart in O(1), not in the size of the largest section so far.
std::string tir_sections_text(long lines) {
  std::string s = "[BIG]\n";
  for (long i = 0; i < lines / 2; ++i) s += "K" + std::to_string(i) + " = 1\n";
  for (long i = 0; i < lines / 2; ++i) s += "[S" + std::to_string(i) + "]\n";
  return s;
}

void BM_TirFileManySections(benchmark::State& state) {
  const std::string text = tir_sections_text(state.range(0));
  for (auto _ : state) {
    auto f = deckhand::tire_io::TirFile::parse(text, "bench.tir");
    benchmark::DoNotOptimize(f.sections().data());
  }
  state.SetComplexityN(state.range(0));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_TirFileManySections)->Arg(50000)->Arg(200000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity();

}  // namespace

BENCHMARK_MAIN();
