// The run folder as the scenario's `output` section asks (docs/report-data.md, "What `output`
// changes"): rows every K-th step, trajectory.h5 read back like trajectory.csv, files left out,
// and the same flight whatever is written.
#include "triflock/io/run_output.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "triflock/io/output_error.hpp"
#include "triflock/io/plot.hpp"
#include "triflock/io/trajectory_file.hpp"
#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::io {
namespace {

namespace fs = std::filesystem;

// five UAVs past a wall: mode changes, followers, events; 4 s of flight (201 states)
constexpr const char* kFlight =
    "format: triflock/1\n"
    "name: outputs\n"
    "sim: {dt: 0.02, max_time: 4}\n"
    "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
    "swarm: {count: 5}\n"
    "mission: {goal: [12, 0, 1.2]}\n"
    "obstacles:\n  - wall: {from: [1.5, -1], to: [1.5, 1], height: 2.5}\n";

struct TempFolder {
  fs::path dir;
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "triflock-output-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp");
    dir = pattern;
  }
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Flies kFlight with `sets` into `dir` as triflock run does (wall time 0, so that the bytes compare).
sim::WorldDef Fly(const fs::path& dir, const std::vector<std::string>& sets) {
  scenario::LoadOptions options;
  options.overrides = sets;
  const sim::WorldDef def = scenario::LoadScenarioText(kFlight, "outputs.yaml", options);
  const sim::World world = sim::BuildWorld(def);
  PrepareRunFolder(dir);
  sim::Simulation sim(world, 1);
  RunRecorder recorder(dir, scenario::ResolvedYaml(def), def.output);
  recorder.Record(sim);
  while (!sim.Finished()) {
    sim.Step();
    recorder.Record(sim);
  }
  recorder.Finish(sim, 0.0, false);
  return def;
}

std::vector<TrajectoryRow> Rows(const fs::path& path) {
  std::vector<TrajectoryRow> rows;
  ReadTrajectory(path, [&](const TrajectoryRow& row) { rows.push_back(row); });
  return rows;
}

TEST(RunOutput, EveryKRecordsTheInitialStateAndEveryKthStepOfTheSameFlight) {
  TempFolder all, some;
  Fly(all.dir, {});
  Fly(some.dir, {"output.every=7"});
  const auto all_rows = Lines(Read(all.dir / "trajectory.csv"));
  const auto some_rows = Lines(Read(some.dir / "trajectory.csv"));
  const std::size_t uavs = 5, states = (all_rows.size() - 1) / uavs;
  ASSERT_EQ(states, 201u);  // 4 s at 0.02 s: the initial state and 200 steps
  // the header, then steps 0, 7, ..., 196: the very rows of the every-step file
  std::vector<std::string> expected = {all_rows[0]};
  for (std::size_t step = 0; step < states; step += 7) {
    for (std::size_t i = 0; i < uavs; ++i) expected.push_back(all_rows[1 + step * uavs + i]);
  }
  EXPECT_EQ(some_rows, expected);

  // timeseries.csv follows `every`; messages_sent counts every step since the row before
  const auto all_series = Lines(Read(all.dir / "timeseries.csv"));
  const auto some_series = Lines(Read(some.dir / "timeseries.csv"));
  ASSERT_EQ(all_series.size(), 1 + states);
  ASSERT_EQ(some_series.size(), 1 + (states + 6) / 7);
  EXPECT_EQ(some_series[0], all_series[0]);
  long long sent_all = 0, sent_some = 0;
  // (messages_sent is the fifth column; the swarm metrics follow it)
  const auto fields = [](const std::string& line) {
    std::vector<std::string> out(1);
    for (char c : line) {
      if (c == ',') {
        out.emplace_back();
      } else {
        out.back() += c;
      }
    }
    return out;
  };
  const auto messages = [&](const std::string& line) { return std::stoll(fields(line).at(4)); };
  const auto all_but_messages = [&](const std::string& line) {
    std::vector<std::string> f = fields(line);
    f.erase(f.begin() + 4);
    return f;
  };
  for (std::size_t k = 1; k < all_series.size(); ++k) {
    sent_all += messages(all_series[k]);
    if ((k - 1) % 7 == 0) {
      const std::string& row = some_series[1 + (k - 1) / 7];
      EXPECT_EQ(all_but_messages(row), all_but_messages(all_series[k])) << k;
    }
  }
  for (std::size_t k = 1; k < some_series.size(); ++k) sent_some += messages(some_series[k]);
  // the rows up to step 196 hold the messages of steps 0..196
  long long sent_to_196 = 0;
  for (std::size_t k = 1; k <= 197; ++k) sent_to_196 += messages(all_series[k]);
  EXPECT_EQ(sent_some, sent_to_196);
  EXPECT_GT(sent_all, 0);
}

TEST(RunOutput, TheFlightIsTheSameWhateverIsWritten) {
  TempFolder base;
  Fly(base.dir, {});
  const std::string metrics = Read(base.dir / "metrics.json");
  const std::string report = Read(base.dir / "report.html");
  const std::string events = Read(base.dir / "events.jsonl");
  ASSERT_FALSE(events.empty());
  for (const std::vector<std::string>& sets : std::vector<std::vector<std::string>>{
           {"output.every=3"},
           {"output.trajectory=hdf5"},
           {"output.trajectory=none"},
           {"output.events=false"},
           {"output={every: 50, trajectory: hdf5, events: false}"}}) {
    TempFolder other;
    Fly(other.dir, sets);
    SCOPED_TRACE(sets[0]);
    // metrics.json and the report come from the flight, not from what was written
    EXPECT_EQ(Read(other.dir / "metrics.json"), metrics);
    EXPECT_EQ(Read(other.dir / "report.html"), report);
    if (fs::exists(other.dir / "events.jsonl")) EXPECT_EQ(Read(other.dir / "events.jsonl"), events);
  }
}

TEST(RunOutput, FilesLeftOutAreNotWritten) {
  TempFolder none;
  Fly(none.dir, {"output.trajectory=none", "output.events=false"});
  EXPECT_FALSE(fs::exists(none.dir / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(none.dir / "trajectory.h5"));
  EXPECT_FALSE(fs::exists(none.dir / "events.jsonl"));
  for (const char* kept : {"timeseries.csv", "scenario.resolved.yaml", "report.html", "metrics.json"}) {
    EXPECT_TRUE(fs::exists(none.dir / kept)) << kept;
  }
  for (const auto& entry : fs::directory_iterator(none.dir)) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  }
  EXPECT_NE(Read(none.dir / "scenario.resolved.yaml").find("output:\n  every: 1\n  trajectory: none\n  events: false\n"),
            std::string::npos);
  // a folder reused by a run that writes less keeps nothing of the earlier run
  TempFolder reused;
  Fly(reused.dir, {"output.trajectory=hdf5"});
  ASSERT_TRUE(fs::exists(reused.dir / "trajectory.h5"));
  Fly(reused.dir, {"output.trajectory=none", "output.events=false"});
  EXPECT_FALSE(fs::exists(reused.dir / "trajectory.h5"));
  EXPECT_FALSE(fs::exists(reused.dir / "events.jsonl"));
  // the defaults write no `output` section: the resolved scenario keeps its bytes
  TempFolder defaults;
  Fly(defaults.dir, {});
  EXPECT_EQ(Read(defaults.dir / "scenario.resolved.yaml").find("output:"), std::string::npos);
}

TEST(RunOutput, Hdf5RoundTripMatchesTheCsvOfTheSameFlight) {
  TempFolder csv, h5;
  Fly(csv.dir, {"output.every=4"});
  Fly(h5.dir, {"output.every=4", "output.trajectory=hdf5"});
  EXPECT_FALSE(fs::exists(h5.dir / "trajectory.csv"));
  EXPECT_EQ(FindTrajectory(h5.dir), h5.dir / "trajectory.h5");
  EXPECT_EQ(FindTrajectory(csv.dir), csv.dir / "trajectory.csv");
  const auto from_csv = Rows(csv.dir / "trajectory.csv");
  const auto from_h5 = Rows(h5.dir / "trajectory.h5");
  ASSERT_EQ(from_csv.size(), 5u * 51u);
  ASSERT_EQ(from_h5.size(), from_csv.size());
  bool some_follower = false, some_mode = false;
  for (std::size_t k = 0; k < from_csv.size(); ++k) {
    const TrajectoryRow& a = from_csv[k];
    const TrajectoryRow& b = from_h5[k];
    SCOPED_TRACE(k);
    EXPECT_NEAR(a.t, b.t, 0.5e-4);  // the csv's 4 decimals
    EXPECT_EQ(a.id, b.id);
    // the csv's 5 decimals against float32 (docs/report-data.md)
    for (const auto& [p, q] : {std::pair{a.x, b.x}, std::pair{a.y, b.y}, std::pair{a.z, b.z}}) {
      EXPECT_NEAR(p, q, 0.5e-5 + std::fabs(q) * 0x1p-24);
    }
    EXPECT_EQ(a.mode, b.mode);
    EXPECT_NE(b.mode, kUnknownMode);
    EXPECT_EQ(a.leader, b.leader);
    some_follower = some_follower || b.leader >= 0;
    some_mode = some_mode || b.mode != from_h5[0].mode;
  }
  EXPECT_TRUE(some_follower);
  EXPECT_TRUE(some_mode);
}

TEST(RunOutput, Hdf5WriterAppendsAcrossChunksAndLeavesNothingUncommitted) {
  TempFolder folder;
  const fs::path path = folder.dir / "trajectory.h5";
  constexpr std::size_t kUavs = 70'001;  // several flushes of whole chunks and a partial last one
  std::vector<double> x(kUavs), y(kUavs), z(kUavs);
  std::vector<core::Mode> modes(kUavs);
  std::vector<std::int32_t> leaders(kUavs);
  for (std::size_t i = 0; i < kUavs; ++i) {
    x[i] = 0.25 * static_cast<double>(i);
    y[i] = -1.5;
    z[i] = 1e-3 * static_cast<double>(i % 1000);
    modes[i] = static_cast<core::Mode>(i % core::kModeCount);
    leaders[i] = static_cast<std::int32_t>(i) - 1;
  }
  {
    Hdf5TrajectoryWriter writer(path, kUavs, 0.02, 1);
    for (int step = 0; step < 5; ++step) writer.Append(0.02 * step, kUavs, x.data(), y.data(), z.data(), modes.data(), leaders.data());
    EXPECT_FALSE(fs::exists(path));  // not before Commit
  }
  EXPECT_FALSE(fs::exists(path));  // an uncommitted writer leaves nothing, partial or not
  EXPECT_FALSE(fs::exists(folder.dir / "trajectory.h5.partial"));
  {
    Hdf5TrajectoryWriter writer(path, kUavs, 0.02, 1);
    for (int step = 0; step < 5; ++step) writer.Append(0.02 * step, kUavs, x.data(), y.data(), z.data(), modes.data(), leaders.data());
    writer.Commit();
  }
  std::size_t k = 0;
  ReadTrajectory(path, [&](const TrajectoryRow& row) {
    const std::size_t i = k % kUavs;
    ASSERT_EQ(row.id, static_cast<std::int32_t>(i));
    ASSERT_EQ(row.t, 0.02 * static_cast<double>(k / kUavs));
    ASSERT_EQ(row.x, static_cast<double>(static_cast<float>(x[i])));
    ASSERT_EQ(row.z, static_cast<double>(static_cast<float>(z[i])));
    ASSERT_EQ(row.mode, i % core::kModeCount);
    ASSERT_EQ(row.leader, leaders[i]);
    ++k;
  });
  EXPECT_EQ(k, 5 * kUavs);
}

TEST(RunOutput, Hdf5ErrorsNameThePath) {
  TempFolder folder;
  const fs::path missing = folder.dir / "no-such-folder" / "trajectory.h5";
  try {
    Hdf5TrajectoryWriter writer(missing, 1, 0.02, 1);
    ADD_FAILURE() << "created a file in a missing folder";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder/trajectory.h5.partial: cannot create"), std::string::npos)
        << e.what();
  }
  std::ofstream(folder.dir / "trajectory.h5") << "t,id\n";
  try {
    ReadTrajectory(folder.dir / "trajectory.h5", [](const TrajectoryRow&) {});
    ADD_FAILURE() << "read a text file as HDF5";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory.h5: not an HDF5 file"), std::string::npos) << e.what();
  }
  TempFolder empty;
  try {
    FindTrajectory(empty.dir);
    ADD_FAILURE() << "found a trajectory in an empty folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no trajectory.csv or trajectory.h5"), std::string::npos) << e.what();
  }
}

TEST(RunOutput, PlotDrawsTheSameFiguresFromHdf5) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  TempFolder csv, h5;
  Fly(csv.dir, {});
  Fly(h5.dir, {"output.trajectory=hdf5"});
  ASSERT_EQ(PlotRun(csv.dir).size(), 6u);
  ASSERT_EQ(PlotRun(h5.dir).size(), 6u);
  // the same paths, drawn from float32 instead of 5 decimals: the SVGs' coordinates agree
  for (const char* name : {"trajectories.svg", "topview.svg"}) {
    const std::string a = Read(csv.dir / name), b = Read(h5.dir / name);
    EXPECT_GT(b.size(), 1000u) << name;
    EXPECT_NEAR(static_cast<double>(a.size()), static_cast<double>(b.size()), 0.01 * static_cast<double>(a.size()))
        << name;
  }
  TempFolder none;
  Fly(none.dir, {"output.trajectory=none"});
  try {
    PlotRun(none.dir);
    ADD_FAILURE() << "plotted a run without a trajectory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("output.trajectory: none"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace triflock::io
