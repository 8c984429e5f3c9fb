// `triflock compare`: the same worlds flown by several flocking algorithms, scored side by
// side (docs/compare.md). Built on the sweep (sweep.hpp): every scenario x algorithm x seed is
// one child `triflock run` with `--set swarm.algorithm=<name>`, into
// DIR/runs/<algorithm>/<scenario>-s<seed>/ (every folder kept, for the page's links). DIR gets
// compare.csv (a row a run), compare.md (a row an algorithm) and compare.html (one chart a
// metric, the algorithms side by side, links to each run's report.html).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "triflock/io/sweep.hpp"

namespace triflock::io {

struct CompareOptions {
  std::vector<std::string> paths;                                // scenario files or folders of *.yaml
  std::vector<std::string> algorithms;                           // in the order of the table's rows
  std::optional<std::pair<std::uint64_t, std::uint64_t>> seeds;  // A..B inclusive; none: each scenario's own
  std::vector<std::string> sets;                                 // --set overrides, before swarm.algorithm
  int jobs = 0;                                                  // 0 = every hardware thread
  std::filesystem::path out;
  std::filesystem::path binary;  // the triflock executable that flies each run
  bool progress = false;         // a progress bar on stderr
};

// "a,b,..." into names; throws std::invalid_argument for an empty list, a name that is not one
// of sim::kSwarmAlgorithmNames (as `swarm.algorithm` spells them), or a name given twice.
std::vector<std::string> ParseAlgorithms(std::string_view text);

// One run of compare.csv: the sweep's row and the link to its report.
struct CompareRow {
  SweepRow run;        // run.algorithm is the algorithm flown
  std::string report;  // "runs/<algorithm>/<scenario>-s<seed>/report.html"; empty when none was written
};

inline constexpr std::string_view kCompareCsvHeader =
    "scenario,algorithm,seed,exit,success,uav_count,goals_reached,uav_obstacle,uav_uav,time_to_goal_s,"
    "completion_time_s,messages_sent,safety,order,union,connectivity,obstacle_safety,phi_vel,phi_corr,phi_coll,"
    "phi_wall,phi_disc,phi_cluster,fitness,report";

// One algorithm's row of compare.md (docs/compare.md, "compare.md").
struct CompareSummary {
  std::string algorithm;
  std::int64_t runs = 0;
  std::int64_t succeeded = 0;
  std::int64_t errors = 0;        // runs that did not finish normally: exit not 0 or 1, or no metrics
  std::int64_t goal_reached = 0;  // runs whose team reached its goal
  std::int64_t uav_obstacle = 0, uav_uav = 0, runs_with_contacts = 0;
  // medians over the runs that wrote metrics (time to goal: over those whose team reached it)
  std::optional<double> time_to_goal_s, order, safety, union_share, fitness, messages_sent;
};

// Every run of the comparison in compare.csv's order: scenarios as given (a folder's *.yaml by
// name), then algorithms as given, then seeds ascending. Each scenario is loaded with each
// algorithm to check it before anything flies; bad input throws std::invalid_argument or
// scenario::ScenarioError.
std::vector<SweepRun> PlanCompare(const CompareOptions& options);

std::vector<CompareSummary> SummarizeCompare(const std::vector<CompareRow>& rows,
                                             const std::vector<std::string>& algorithms);
std::string CompareCsv(const std::vector<CompareRow>& rows);
std::string CompareMarkdown(const std::vector<CompareRow>& rows, const std::vector<std::string>& algorithms);
// The page's data (docs/compare.md, "compare.html") and the page itself.
nlohmann::ordered_json CompareData(const std::vector<CompareRow>& rows, const std::vector<std::string>& algorithms);
std::string CompareHtml(const nlohmann::ordered_json& data);

// Runs the comparison; returns the exit status: 0 every run succeeded, 1 some did not, 130
// interrupted (the files then hold the runs that flew). Bad input throws before anything is
// flown; an output that cannot be written throws OutputError.
int RunCompare(const CompareOptions& options);

}  // namespace triflock::io
