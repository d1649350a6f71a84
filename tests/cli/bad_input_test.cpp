// Issue 9, end to end: bad input never gives a quiet wrong answer. Each test runs the real
// `deckhand` binary on a corrupted copy of shipped data or with an abused option, and
// checks the exit code (cli/cli_errors.hpp: 1 input refused, 2 result not trustworthy,
// 105+ command-line syntax), that the message names the place (file:line:column, the key
// or the option) and that nothing was written.
#include <gtest/gtest.h>

#include "deckhand/dds/shm_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kExe = DECKHAND_EXE;
const std::string kSrc = DECKHAND_SOURCE_DIR;

struct Result {
  int rc = -1;
  std::string out;
  std::string err;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("deckhand_bad_input_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs deckhand with `args` (a shell word list) in the test folder.
  Result run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = "cd '" + dir_.string() + "' && timeout 120 '" + kExe + "' " + args + " > '" + out.string() +
                            "' 2> '" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    Result r;
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // A copy of the shipped measurement (deck_trial_07) with `edit` applied to its CSV lines.
  std::string measurement(const std::string& stem, void (*edit)(std::vector<std::string>&)) const {
    const std::string base = kSrc + "/data/measurements/deck_trial_07";
    std::vector<std::string> lines;
    std::istringstream in(read_file(base + ".csv"));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    edit(lines);
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    write_file(path(stem + ".csv"), text);
    fs::copy_file(base + ".yaml", path(stem + ".yaml"));
    return stem + ".csv";
  }

  // Files in the test folder (to show that a failed command wrote nothing).
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Replaces cell `col` (0-based) of CSV line `i`.
void set_cell(std::vector<std::string>& lines, std::size_t i, std::size_t col, const std::string& value) {
  std::vector<std::string> cells;
  std::stringstream ss(lines[i]);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  while (cells.size() <= col) cells.emplace_back();
  cells[col] = value;
  std::string l;
  for (std::size_t k = 0; k < cells.size(); ++k) l += (k ? "," : "") + cells[k];
  lines[i] = l;
}

// Adds `offset` to every time stamp (line 0 is a comment, 1 the header).
void shift_times(std::vector<std::string>& lines, double offset) {
  for (std::size_t i = 2; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const auto comma = lines[i].find(',');
    std::ostringstream t;
    t.precision(17);
    t << std::stod(lines[i].substr(0, comma)) + offset;
    lines[i] = t.str() + lines[i].substr(comma);
  }
}

// ---------------------------------------------------------------- absurd values

TEST_F(BadInput, AbsurdMeasurementCellIsRefusedNamingFileLineAndColumn) {
  const std::string csv = measurement("absurd", [](std::vector<std::string>& l) { set_cell(l, 3, 6, "1e308"); });
  const Result c = run("compare " + csv + " -q --json out.json");
  EXPECT_EQ(c.rc, 1) << c.err;
  EXPECT_TRUE(contains(c.err, "absurd.csv:4:7")) << c.err;
  EXPECT_TRUE(contains(c.err, "probe_fy_N")) << c.err;
  EXPECT_TRUE(contains(c.err, "[-1e+07, 1e+07] N")) << c.err;
  const Result d = run("diagnose " + csv + " -q");
  EXPECT_EQ(d.rc, 1) << d.err;
  EXPECT_FALSE(contains(d.out, "verdict")) << d.out;
  EXPECT_FALSE(fs::exists(path("out.json")));
}

TEST_F(BadInput, AbsurdRigCellIsRefusedNamingLineAndColumn) {
  std::vector<std::string> lines;
  std::istringstream in(read_file(kSrc + "/data/rig/airtrac_brush_noise20.csv"));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  set_cell(lines, 4, 6, "1e308");
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  write_file(path("rig.csv"), text);
  const Result r = run("tire fit --rig rig.csv --start " + kSrc + "/data/tires/airtrac_600_6.yaml --out fitted.tir");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "rig.csv:5: column 7 (fy_N)")) << r.err;
  EXPECT_FALSE(fs::exists(path("fitted.tir")));
}

TEST_F(BadInput, AbsurdScenarioDurationIsRefusedNamingTheKey) {
  std::string text = read_file(kSrc + "/data/scenarios/case1_lateral.yaml");
  const auto at = text.find("duration_s:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "duration_s: 1e20");
  // The scenario names its vehicle by name: it resolves from the data folder anywhere.
  write_file(path("long.yaml"), text);
  const Result r = run("run long.yaml --out run.csv");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "long.yaml:")) << r.err;
  EXPECT_TRUE(contains(r.err, "duration_s")) << r.err;
  EXPECT_TRUE(contains(r.err, "(0, 100000] s")) << r.err;
  EXPECT_FALSE(fs::exists(path("run.csv")));
}

TEST_F(BadInput, NanNegativeAndZeroOptionsAreRefusedNamingTheOption) {
  const std::string tire = kSrc + "/data/tires/seahawk_main.yaml";
  const std::string scen = kSrc + "/data/scenarios/case1_lateral.yaml";
  const std::string meas = kSrc + "/data/measurements/deck_trial_07.csv";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"tire sweep --tire " + tire + " --fz nan --alpha-deg 0:10:5", "--fz"},
      {"tire sweep --tire " + tire + " --fz 38000 --mu -1 --alpha-deg 0:10:5", "--mu"},
      {"tire sweep --tire " + tire + " --fz 38000 --mu nan --alpha-deg 0:10:5", "--mu"},
      {"tire sweep --tire " + tire + " --fz 38000 --alpha-deg 0:inf:5", "--alpha-deg"},
      {"tire step --tire " + tire + " --fz 38000 --speed-mps 1e-12 --alpha-deg 5", "--speed-mps"},
      {"run " + scen + " --output-rate 0", "--output-rate"},
      {"run " + scen + " --rtol 1e308", "--rtol"},
      {"synth " + scen + " --duration -1 --out s.csv", "--duration"},
      {"synth " + scen + " --jitter nan --out s.csv", "--jitter"},
      {"synth " + scen + " --noise probe_fy_N=-5 --out s.csv", "noise"},
      {"compare " + meas + " --rtol nan", "--rtol"},
      {"compare " + meas + " --threads 0", "--threads"},
      {"compare " + meas + " -q --effects +sensor_bias --effect-channel sensor_bias=nosuch_N", "nosuch_N"},
      {"run " + scen + " --effect-param castor_friction.torque_Nm=nan", "--effect-param"},
  };
  for (const auto& [args, option] : cases) {
    const Result r = run(args);
    EXPECT_NE(r.rc, 0) << args;
    EXPECT_TRUE(contains(r.err, option)) << args << "\n" << r.err;
    EXPECT_FALSE(contains(r.out, "nan")) << args << "\n" << r.out;
    EXPECT_FALSE(contains(r.err, "internal error")) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(path("s.csv")));
}

// ---------------------------------------------------------------- missing coefficients

TEST_F(BadInput, TruncatedTirFileIsRefusedInsteadOfPrintingNan) {
  std::istringstream in(read_file(kSrc + "/data/tires/seahawk_main.tir"));
  std::string cut;
  std::string l;
  for (int i = 0; i < 60 && std::getline(in, l); ++i) cut += l + "\n";
  write_file(path("cut.tir"), cut);
  for (const std::string& cmd : std::vector<std::string>{"tire sweep --tire cut.tir --fz 38000 --alpha-deg 0:10:5",
                                "tire step --tire cut.tir --fz 38000 --alpha-deg 5",
                                "tire table --tire cut.tir", "tire export-tir --tire cut.tir --out back.tir"}) {
    const Result r = run(cmd);
    EXPECT_EQ(r.rc, 1) << cmd << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "cut.tir")) << r.err;
    EXPECT_TRUE(contains(r.err, "required key missing")) << r.err;
    EXPECT_FALSE(contains(r.out, "nan")) << r.out;
  }
  write_file(path("nan.tir"), read_file(kSrc + "/data/tires/seahawk_main.tir") + "");
  std::string text = read_file(path("nan.tir"));
  const auto at = text.find("\nPDY1 ");
  text.replace(at, text.find('\n', at + 1) - at, "\nPDY1 = nan");
  write_file(path("nan.tir"), text);
  const Result n = run("tire sweep --tire nan.tir --fz 38000 --alpha-deg 0:10:5");
  EXPECT_EQ(n.rc, 1);
  EXPECT_TRUE(contains(n.err, "PDY1")) << n.err;
  EXPECT_FALSE(fs::exists(path("back.tir")));
}

// ---------------------------------------------------------------- time offsets

TEST_F(BadInput, MeasurementTimeOffsetsAreRefusedNamingTheFirstSample) {
  const std::string late = measurement("late", [](std::vector<std::string>& l) { shift_times(l, 100.0); });
  const Result a = run("compare " + late + " -q");
  EXPECT_EQ(a.rc, 1) << a.err;
  EXPECT_TRUE(contains(a.err, "late.csv:3:1")) << a.err;
  EXPECT_TRUE(contains(a.err, "starts at 100 s")) << a.err;
  const std::string early = measurement("early", [](std::vector<std::string>& l) { shift_times(l, -100.0); });
  const Result b = run("compare " + early + " -q");
  EXPECT_EQ(b.rc, 1) << b.err;
  EXPECT_TRUE(contains(b.err, "early.csv:3:1")) << b.err;
  EXPECT_FALSE(contains(b.err, "reserve")) << b.err;
}

// ---------------------------------------------------------------- contradictory switches

TEST_F(BadInput, ContradictorySwitchesAreRefusedInOptionsAndFiles) {
  const std::string scen = kSrc + "/data/scenarios/case1_lateral.yaml";
  const Result r = run("run " + scen + " --effects +turn_slip,-turn_slip --out run.csv");
  EXPECT_NE(r.rc, 0);
  EXPECT_TRUE(contains(r.err, "--effects")) << r.err;
  EXPECT_TRUE(contains(r.err, "turn_slip")) << r.err;
  EXPECT_FALSE(fs::exists(path("run.csv")));
  write_file(path("model.yaml"), "effects: \"+castor_friction,-castor_friction\"\n");
  const Result m = run("compare " + kSrc + "/data/measurements/deck_trial_07.csv --model model.yaml -q");
  EXPECT_EQ(m.rc, 1) << m.err;
  EXPECT_TRUE(contains(m.err, "model.yaml:1: effects")) << m.err;
}

// ---------------------------------------------------------------- too few samples

TEST_F(BadInput, TooFewSamplesGiveNoMetricsAndNoVerdict) {
  const std::string two = measurement("two", [](std::vector<std::string>& l) { l.resize(5); });
  const Result c = run("compare " + two + " -q --json metrics.json");
  EXPECT_EQ(c.rc, 2) << c.err;
  EXPECT_TRUE(contains(c.err, "at least 10")) << c.err;
  EXPECT_FALSE(contains(c.out, "NaN")) << c.out;
  const Result d = run("diagnose " + two + " -q --json verdict.json");
  EXPECT_EQ(d.rc, 2) << d.err;
  EXPECT_FALSE(contains(d.out, "nothing is missing")) << d.out;
  EXPECT_FALSE(fs::exists(path("metrics.json")));
  EXPECT_FALSE(fs::exists(path("verdict.json")));
}

// ---------------------------------------------------------------- duplicates

TEST_F(BadInput, DuplicateKeysAreRefusedNamingTheKeyAndBothLines) {
  write_file(path("dup.yaml"), read_file(kSrc + "/data/scenarios/case1_lateral.yaml") + "duration_s: 5\n");
  const Result r = run("run dup.yaml");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "dup.yaml:")) << r.err;
  EXPECT_TRUE(contains(r.err, "duration_s: duplicate key (first at line")) << r.err;
  const std::string csv = measurement("dupside", [](std::vector<std::string>&) {});
  write_file(path("dupside.yaml"), read_file(path("dupside.yaml")) + "deck_mu: 0.5\n");
  const Result c = run("compare " + csv + " -q");
  EXPECT_EQ(c.rc, 1) << c.err;
  EXPECT_TRUE(contains(c.err, "dupside.yaml:")) << c.err;
  EXPECT_TRUE(contains(c.err, "deck_mu: duplicate key")) << c.err;
}

// ---------------------------------------------------------------- failed fits

TEST_F(BadInput, UnconvergedFitExitsTwoAndWritesNoTir) {
  const Result r = run("tire fit --rig " + kSrc + "/data/rig/airtrac_brush_noise20.csv --start " + kSrc +
                       "/data/tires/airtrac_600_6.yaml --max-iterations 1 --out fitted.tir");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "NO_CONVERGENCE")) << r.err;
  EXPECT_TRUE(contains(r.err, "nothing written")) << r.err;
  EXPECT_FALSE(fs::exists(path("fitted.tir")));
}

// ---------------------------------------------------------------- outputs

TEST_F(BadInput, FailedCommandsLeaveExistingOutputsAndTheFolderUntouched) {
  const std::string scen = kSrc + "/data/scenarios/case1_lateral.yaml";
  write_file(path("keep.csv"), "precious\n");
  const std::vector<std::string> before = files();
  // Two outputs on one path, an output onto the input, a refused option after the outputs.
  for (const std::string& cmd : std::vector<std::string>{"run " + scen + " --out keep.csv --plot keep.csv",
                                "run " + scen + " --out keep.csv --output-rate 0",
                                "tire export-tir --tire keep.csv --out keep.csv",
                                "synth " + scen + " --out new/s.csv --jitter 2"}) {
    const Result r = run(cmd);
    EXPECT_NE(r.rc, 0) << cmd;
    EXPECT_EQ(read_file(path("keep.csv")), "precious\n") << cmd;
    EXPECT_EQ(files(), before) << cmd << "\n" << r.err;
  }
  // A successful run writes both files at once.
  const Result ok = run("run " + scen + " --out keep.csv --plot keep.svg");
  EXPECT_EQ(ok.rc, 0) << ok.err;
  EXPECT_NE(read_file(path("keep.csv")), "precious\n");
  EXPECT_TRUE(fs::exists(path("keep.yaml")));
  EXPECT_TRUE(fs::exists(path("keep.svg")));
  for (const auto& f : files()) EXPECT_FALSE(contains(f, "partial")) << f;
}

// `deckhand control` (SimControl from the shell): malformed commands are refused before any
// DDS traffic; a command nobody reads exits 1 saying so instead of claiming it was sent.
TEST_F(BadInput, ControlCommandsThatCannotBeSentAreRefusedNamingWhy) {
  Result r = run("control set deck_mu");
  EXPECT_NE(r.rc, 0);
  EXPECT_TRUE(contains(r.err, "value")) << r.err;
  r = run("control set deck_mu nan");
  EXPECT_NE(r.rc, 0);
  EXPECT_TRUE(contains(r.err, "value")) << r.err;
  r = run("control start now");
  EXPECT_NE(r.rc, 0);
  EXPECT_TRUE(contains(r.err, "takes no name")) << r.err;
  r = run("control list");
  EXPECT_EQ(r.rc, 0) << r.err;
  for (const char* name : {"deck_mu", "ship_motion_scale", "tire_service_failure", "rsd_axis_x_stuck",
                           "sensor_castor_frozen", "sensor_probe_bias", "clear_all"}) {
    EXPECT_TRUE(contains(r.out, name)) << name << " missing from:\n" << r.out;
  }
  // Domain 99 of this test: no core there.
  ::setenv("DECKHAND_DOMAIN_ID", "99", 1);
  r = run("control start --timeout 0.5");
  ::unsetenv("DECKHAND_DOMAIN_ID");
  deckhand::dds::remove_domain_shm_files(99);
  EXPECT_EQ(r.rc, 1);
  EXPECT_TRUE(contains(r.err, "no sim_core reads SimControl")) << r.err;
}

}  // namespace
