// `triflock sweep`: many flights, one table (docs/worlds.md, "Sweeps").
// Every scenario x seed is flown by a child process of the triflock binary
// (`triflock run ... -q --threads 1`) into DIR/runs/<scenario>-s<seed>/, so a
// crash is one failed row; J such children run at once. DIR/sweep.csv gets a
// row a run in a fixed order (scenarios as given, a folder's *.yaml by name,
// then seeds ascending), DIR/summary.json the totals.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace triflock::io {

enum class SweepKeep { kNone, kFailed, kAll };

struct SweepOptions {
  std::vector<std::string> paths;                                // scenario files or folders of *.yaml
  std::optional<std::pair<std::uint64_t, std::uint64_t>> seeds;  // A..B inclusive; none: each scenario's own seed
  std::vector<std::string> sets;                                 // --set overrides, passed to every run
  int jobs = 0;                                                  // 0 = every hardware thread
  SweepKeep keep = SweepKeep::kFailed;
  std::filesystem::path out;
  std::filesystem::path binary;  // the triflock executable that flies each run
  bool progress = false;         // a progress bar on stderr
  std::string command = "sweep";  // the command named in error messages
};

// One run's row of sweep.csv (and of compare.csv, which adds the algorithm and the swarm metrics).
struct SweepRow {
  std::string scenario;
  std::string algorithm;  // the --set swarm.algorithm of the run; empty: the scenario's own
  std::uint64_t seed = 0;
  int uavs_declared = 0;  // swarm.count as loaded (for grouping when a run wrote no metrics)
  int exit = -1;          // the child's exit status; 128 + signal when killed
  bool success = false;
  std::optional<int> uav_count, goals_reached;
  std::optional<std::int64_t> uav_obstacle, uav_uav, messages_sent;
  std::optional<double> time_to_goal_s, completion_time_s, leader_path_m, optimum_m;
  std::array<std::optional<double>, 12> swarm;  // metrics.json `swarm`, in kSwarmMetricNames' order
  double wall_time_s = 0;
  std::optional<double> PathRatio() const;
};

// A failed run's first cause, in this order (summary.json `failures`, compare.md's failed runs):
// the run did not finish normally (exit other than 0 or 1, or no metrics), the team goal was never
// reached, some UAV never reached its goal, contacts only.
enum class SweepFailure { kNone, kError, kTeamGoalNotReached, kUavsShortOfGoal, kContactsOnly };
SweepFailure FailureOf(const SweepRow& row);

inline constexpr std::string_view kSweepCsvHeader =
    "scenario,seed,exit,success,uav_count,goals_reached,uav_obstacle,uav_uav,time_to_goal_s,completion_time_s,"
    "leader_path_m,optimum_m,path_ratio,messages_sent,wall_time_s";

// "A..B" or "A"; throws std::invalid_argument.
std::pair<std::uint64_t, std::uint64_t> ParseSeedRange(std::string_view text);
// "none", "failed", "all"; throws std::invalid_argument.
SweepKeep ParseSweepKeep(std::string_view text);

// UAV 0's path length in a trajectory.csv (t,id,x,y,z,...), or a trajectory.h5 by its extension,
// over the rows with t <= until_s; nullopt when the file cannot be read.
std::optional<double> LeaderPathLength(const std::filesystem::path& trajectory_csv, double until_s);

// worlds.csv in `folder` as name -> optimum_m (empty when there is none).
std::map<std::string, double> ReadWorldsCsv(const std::filesystem::path& folder);

std::string SweepCsv(const std::vector<SweepRow>& rows);
nlohmann::ordered_json SweepSummary(const std::vector<SweepRow>& rows);

// One scenario x seed of a sweep, planned before anything flies.
struct SweepRun {
  std::filesystem::path file;         // the scenario file
  std::string scenario;               // the file's stem
  std::optional<std::uint64_t> seed;  // passed as --seed; none: the scenario's own
  std::uint64_t row_seed = 0;         // the seed in sweep.csv
  int uavs = 0;                       // swarm.count as loaded
  std::optional<double> optimum_m;    // from worlds.csv
  std::string algorithm;              // passed as --set swarm.algorithm=<name> after the sweep's sets; empty: none
};

// The run's folder under OUT/runs/: <scenario>-s<seed>, under <algorithm>/ when the run names one.
std::filesystem::path RunFolder(const SweepRun& run);

// Every run of the sweep in sweep.csv's order; loads each scenario once to check it.
// Bad input throws std::invalid_argument or scenario::ScenarioError.
std::vector<SweepRun> PlanSweep(const SweepOptions& options);

// Flies one run in a child process into OUT/runs/RunFolder(run) and reads its row
// back (the folder is removed after unless --keep says otherwise). Never throws: a
// folder that cannot be made or read is a failed row.
SweepRow FlySweepRun(const SweepOptions& options, const SweepRun& run);

// Makes OUT/runs/; throws OutputError naming the folder.
void PrepareSweepOutput(const SweepOptions& options);

// Flies every run, J at once (SweepOptions::jobs), with the progress bar when asked; a
// SIGINT or SIGTERM stops handing out runs and sets `interrupted`. Returns the rows of the
// runs that flew, in the order of `runs`.
std::vector<SweepRow> FlySweepRuns(const SweepOptions& options, const std::vector<SweepRun>& runs, bool& interrupted);

// Writes OUT/sweep.csv and OUT/summary.json (OutputError when it cannot) and removes an
// empty OUT/runs/ unless every folder is kept; returns the exit status: 0 when every row
// succeeded, 1 otherwise, 130 when `interrupted`.
int FinishSweep(const SweepOptions& options, const std::vector<SweepRow>& rows, bool interrupted);

// Runs the sweep; returns the exit status: 0 every run succeeded, 1 some did
// not, 130 interrupted. Bad input (no scenarios, an invalid scenario) throws
// std::invalid_argument or scenario::ScenarioError before anything is flown.
int RunSweep(const SweepOptions& options);

}  // namespace triflock::io
