// Runs that never lose what they wrote: SIGINT or SIGTERM stops `triflock run`
// cleanly (exit 130, complete rows so far, metrics.json with "interrupted":
// true), and SIGKILL leaves only *.partial files, never a truncated file under
// its real name.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "process.hpp"

namespace triflock::test {
namespace {

constexpr int kUavs = 63;

// A flight of about an hour of simulated time: far longer than the test waits.
constexpr const char* kLongFlight =
    "format: triflock/1\n"
    "name: long-flight\n"
    "sim: {dt: 0.02, max_time: 10000}\n"
    "arena: {min: [-20, -10, 0], max: [2000, 10, 3]}\n"
    "swarm: {count: 63, leader_start: [0, 0, 1.2]}\n"
    "mission: {goal: [1990, 0, 1.2]}\n"
    "faults: {sensor_noise: 0.005, sensor_dropout: 0.02}\n"
    "obstacles:\n"
    "  - forest: {count: 400, min: [20, -9], max: [1980, 9], size: 0.2, height: 3, seed: 7}\n";

// Starts the flight and returns once it has written trajectory rows to disk.
struct Flight {
  fs::path dir;
  fs::path out;
  std::unique_ptr<Child> child;
};

Flight StartFlight(const std::string& name) {
  Flight flight;
  flight.dir = ScratchDir("signal-" + name);
  fs::create_directories(flight.dir);
  const fs::path scenario = flight.dir / "long-flight.yaml";
  std::ofstream(scenario) << kLongFlight;
  flight.out = flight.dir / "run";
  flight.child = std::make_unique<Child>(
      std::vector<std::string>{"run", scenario.string(), "-o", flight.out.string(), "--quiet"}, flight.dir / "log");
  // the first rows reach the disk after about 1 MiB of them
  const fs::path partial = flight.out / "trajectory.csv.partial";
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(20 * kSlowdown);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < until) {
    if (fs::exists(partial, ec) && fs::file_size(partial, ec) > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GT(fs::file_size(partial, ec), 0u) << "no trajectory rows on disk: " << flight.child->stderr_text();
  return flight;
}

std::vector<fs::path> PartialFiles(const fs::path& dir) {
  std::vector<fs::path> partial;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".partial") partial.push_back(entry.path());
  }
  return partial;
}

// Every line of a CSV file has `fields` fields and ends with a newline.
std::size_t ExpectCompleteRows(const fs::path& file, const std::string& header, std::size_t fields) {
  const std::string text = ReadFile(file);
  EXPECT_EQ(text.rfind(header + "\n", 0), 0u) << file;
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << file << " ends in the middle of a row";
  std::size_t rows = 0;
  std::istringstream lines(text);
  std::string line;
  bool first = true;
  while (std::getline(lines, line)) {
    if (first) {
      first = false;
      continue;
    }
    ++rows;
    const auto commas = static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    if (commas + 1 != fields) {
      ADD_FAILURE() << file << " row " << rows << " has " << commas + 1 << " fields: " << line;
      break;
    }
  }
  return rows;
}

void ExpectInterruptedCleanly(int sig, const std::string& name) {
  Flight flight = StartFlight(name);
  flight.child->Signal(sig);
  ASSERT_TRUE(flight.child->Wait(std::chrono::duration<double>(60 * kSlowdown))) << "still running after the signal";
  EXPECT_EQ(flight.child->exit_code(), 130) << flight.child->stderr_text();
  EXPECT_FALSE(flight.child->signalled());

  EXPECT_TRUE(PartialFiles(flight.out).empty()) << PartialFiles(flight.out).front();
  for (const char* file : {"metrics.json", "trajectory.csv", "events.jsonl", "timeseries.csv", "scenario.resolved.yaml",
                           "report.html"}) {
    EXPECT_TRUE(fs::exists(flight.out / file)) << file;
  }
  const auto metrics = nlohmann::json::parse(ReadFile(flight.out / "metrics.json"));
  EXPECT_TRUE(metrics["interrupted"].get<bool>());
  EXPECT_FALSE(metrics["success"].get<bool>());
  EXPECT_LT(metrics["sim_time_s"].get<double>(), 10000);

  const std::size_t rows = ExpectCompleteRows(flight.out / "trajectory.csv", "t,id,x,y,z,mode,leader", 7);
  EXPECT_GT(rows, 0u);
  EXPECT_EQ(rows % kUavs, 0u) << "every recorded step has a row for each UAV";
  // the steps recorded are the steps simulated: the initial state plus one per step
  EXPECT_EQ(rows / kUavs, metrics["steps"].get<std::size_t>() + 1);

  std::istringstream events(ReadFile(flight.out / "events.jsonl"));
  std::string line;
  while (std::getline(events, line)) {
    EXPECT_TRUE(nlohmann::json::accept(line)) << line;
  }
  fs::remove_all(flight.dir);
}

TEST(Signals, SigintStopsTheRunCleanly) { ExpectInterruptedCleanly(SIGINT, "int"); }

TEST(Signals, SigtermStopsTheRunCleanly) { ExpectInterruptedCleanly(SIGTERM, "term"); }

TEST(Signals, SigkillLeavesOnlyPartialFiles) {
  Flight flight = StartFlight("kill");
  flight.child->Signal(SIGKILL);
  ASSERT_TRUE(flight.child->Wait(std::chrono::seconds(30)));
  EXPECT_TRUE(flight.child->signalled());
  // nothing under a real name: what was written is recognisably unfinished
  for (const auto& entry : fs::directory_iterator(flight.out)) {
    EXPECT_EQ(entry.path().extension(), ".partial") << entry.path() << " passes for a complete file";
  }
  EXPECT_FALSE(PartialFiles(flight.out).empty());
  fs::remove_all(flight.dir);
}

}  // namespace
}  // namespace triflock::test
