// `triflock compare` (docs/compare.md): the sweep's runs, one set per algorithm, and three
// views of them.
#include "triflock/io/compare.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "sweep_fields.hpp"
#include "triflock/io/run_output.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::io {

namespace fs = std::filesystem;
using namespace sweep_fields;

namespace {

// the position of a swarm metric in SweepRow::swarm
constexpr std::size_t SwarmIndex(std::string_view name) {
  for (std::size_t k = 0; k < kSwarmMetricNames.size(); ++k) {
    if (kSwarmMetricNames[k] == name) return k;
  }
  return kSwarmMetricNames.size();
}
constexpr std::size_t kOrder = SwarmIndex("order");
constexpr std::size_t kSafety = SwarmIndex("safety");
constexpr std::size_t kUnion = SwarmIndex("union");
constexpr std::size_t kFitness = SwarmIndex("fitness");
static_assert(kFitness < kSwarmMetricNames.size());

// a run that did not finish normally (it counts as failed and adds no values)
bool IsError(const SweepRow& r) { return FailureOf(r) == SweepFailure::kError; }

std::optional<std::int64_t> Contacts(const SweepRow& r) {
  if (!r.uav_obstacle || !r.uav_uav) return std::nullopt;
  return *r.uav_obstacle + *r.uav_uav;
}

std::string Fixed(const std::optional<double>& v, int decimals) {
  return v ? fmt::format("{:.{}f}", *v, decimals) : std::string("–");
}

// a median of counts: a whole number, or one half
std::string Shortest(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : std::string("–"); }

std::string Percent(std::int64_t part, std::int64_t whole) {
  return whole > 0 ? fmt::format("{:.1f} %", 100.0 * static_cast<double>(part) / static_cast<double>(whole))
                   : std::string("–");
}

// a run's folder name in a sentence: scenario, seed
std::string RunName(const SweepRow& r) { return fmt::format("{} (seed {})", r.scenario, r.seed); }

nlohmann::ordered_json OptJson(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::vector<std::string> ParseAlgorithms(std::string_view text) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  std::string known;
  for (const char* a : sim::kSwarmAlgorithmNames) known += (known.empty() ? "" : ", ") + std::string(a);
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string name(text.substr(begin, comma - begin));
    if (name.empty()) throw std::invalid_argument("--algorithms: an empty name (give a,b,... from " + known + ")");
    if (std::none_of(std::begin(sim::kSwarmAlgorithmNames), std::end(sim::kSwarmAlgorithmNames),
                     [&](const char* a) { return name == a; })) {
      throw std::invalid_argument(fmt::format("--algorithms: '{}' is not an algorithm (one of {})", name, known));
    }
    if (!seen.insert(name).second) throw std::invalid_argument(fmt::format("--algorithms: '{}' given twice", name));
    out.push_back(name);
    begin = comma + 1;
  }
  return out;
}

std::vector<SweepRun> PlanCompare(const CompareOptions& options) {
  if (options.algorithms.empty()) throw std::invalid_argument("compare: no algorithms (--algorithms a,b,...)");
  // one sweep plan per algorithm (each scenario loaded with that algorithm's override),
  // then interleaved: scenario, algorithm, seed
  std::vector<std::vector<SweepRun>> plans;
  for (const std::string& algorithm : options.algorithms) {
    SweepOptions sweep;
    sweep.paths = options.paths;
    sweep.seeds = options.seeds;
    sweep.sets = options.sets;
    sweep.sets.push_back("swarm.algorithm=" + algorithm);
    sweep.out = options.out;
    sweep.command = "compare";
    plans.push_back(PlanSweep(sweep));
    for (SweepRun& run : plans.back()) run.algorithm = algorithm;
  }
  std::vector<SweepRun> runs;
  const std::vector<SweepRun>& first = plans.front();
  for (std::size_t begin = 0; begin < first.size();) {
    std::size_t end = begin;
    while (end < first.size() && first[end].scenario == first[begin].scenario) ++end;
    for (const auto& plan : plans) runs.insert(runs.end(), plan.begin() + static_cast<std::ptrdiff_t>(begin),
                                               plan.begin() + static_cast<std::ptrdiff_t>(end));
    begin = end;
  }
  return runs;
}

std::vector<CompareSummary> SummarizeCompare(const std::vector<CompareRow>& rows,
                                             const std::vector<std::string>& algorithms) {
  std::vector<CompareSummary> out;
  for (const std::string& algorithm : algorithms) {
    CompareSummary s;
    s.algorithm = algorithm;
    std::vector<double> time, order, safety, union_share, fitness, messages;
    for (const CompareRow& row : rows) {
      const SweepRow& r = row.run;
      if (r.algorithm != algorithm) continue;
      ++s.runs;
      if (r.success) ++s.succeeded;
      if (IsError(r)) ++s.errors;
      if (r.time_to_goal_s) {
        ++s.goal_reached;
        time.push_back(*r.time_to_goal_s);
      }
      s.uav_obstacle += r.uav_obstacle.value_or(0);
      s.uav_uav += r.uav_uav.value_or(0);
      if (Contacts(r).value_or(0) > 0) ++s.runs_with_contacts;
      if (r.swarm[kOrder]) order.push_back(*r.swarm[kOrder]);
      if (r.swarm[kSafety]) safety.push_back(*r.swarm[kSafety]);
      if (r.swarm[kUnion]) union_share.push_back(*r.swarm[kUnion]);
      if (r.swarm[kFitness]) fitness.push_back(*r.swarm[kFitness]);
      if (r.messages_sent) messages.push_back(static_cast<double>(*r.messages_sent));
    }
    s.time_to_goal_s = MedianOf(time);
    s.order = MedianOf(order);
    s.safety = MedianOf(safety);
    s.union_share = MedianOf(union_share);
    s.fitness = MedianOf(fitness);
    s.messages_sent = MedianOf(messages);
    out.push_back(std::move(s));
  }
  return out;
}

std::string CompareCsv(const std::vector<CompareRow>& rows) {
  std::string csv(kCompareCsvHeader);
  csv += '\n';
  for (const CompareRow& row : rows) {
    const SweepRow& r = row.run;
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}", r.scenario, r.algorithm, r.seed, r.exit,
                       r.success ? 1 : 0, OptInt(r.uav_count), OptInt(r.goals_reached), OptInt(r.uav_obstacle),
                       OptInt(r.uav_uav), Opt(Micro(r.time_to_goal_s)), Opt(Micro(r.completion_time_s)),
                       OptInt(r.messages_sent));
    for (const auto& v : r.swarm) csv += "," + Opt(v, "{:.6f}");
    csv += "," + row.report + "\n";
  }
  return csv;
}

std::string CompareMarkdown(const std::vector<CompareRow>& rows, const std::vector<std::string>& algorithms) {
  std::set<std::string> scenarios;
  for (const CompareRow& row : rows) scenarios.insert(row.run.scenario);
  const auto count = [](std::size_t n, const char* one, const char* many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
  };
  std::string md = "# triflock compare\n\n";
  md += fmt::format("{} × {}, {}. Medians over the runs that wrote metrics; time to goal over the runs whose team "
                    "reached it (docs/compare.md).\n\n",
                    count(scenarios.size(), "scenario", "scenarios"), count(algorithms.size(), "algorithm", "algorithms"),
                    count(rows.size(), "run", "runs"));
  md += "| algorithm | runs | success | failed (errors) | contacts UAV–obstacle / UAV–UAV (runs) | "
        "time to goal (s), median | goal reached | order | safety | union | fitness | messages |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CompareSummary& s : SummarizeCompare(rows, algorithms)) {
    md += fmt::format("| {} | {} | {} ({}) | {} ({}) | {} / {} ({}) | {} | {} | {} | {} | {} | {} | {} |\n", s.algorithm,
                      s.runs, s.succeeded, Percent(s.succeeded, s.runs), s.runs - s.succeeded, s.errors, s.uav_obstacle,
                      s.uav_uav, s.runs_with_contacts, Fixed(s.time_to_goal_s, 2), s.goal_reached, Fixed(s.order, 3),
                      Fixed(s.safety, 3), Fixed(s.union_share, 3), Fixed(s.fitness, 3), Shortest(s.messages_sent));
  }
  // every failed run by name, so that a failure is never only a count
  std::string failed;
  for (const CompareRow& row : rows) {
    const SweepRow& r = row.run;
    std::string why;
    switch (FailureOf(r)) {
      case SweepFailure::kNone: continue;
      case SweepFailure::kError: why = fmt::format("did not finish (exit {})", r.exit); break;
      case SweepFailure::kTeamGoalNotReached: why = "team goal not reached"; break;
      case SweepFailure::kUavsShortOfGoal:
        why = fmt::format("{} of {} UAVs at their goal", r.goals_reached.value_or(0), r.uav_count.value_or(0));
        break;
      case SweepFailure::kContactsOnly:
        why = fmt::format("contacts: {} UAV–obstacle, {} UAV–UAV", r.uav_obstacle.value_or(0), r.uav_uav.value_or(0));
        break;
    }
    const std::string name = RunName(r);
    failed += row.report.empty() ? fmt::format("- {}, {}: {}\n", r.algorithm, name, why)
                                 : fmt::format("- {}, [{}]({}): {}\n", r.algorithm, name, row.report, why);
  }
  if (!failed.empty()) md += "\nFailed runs:\n\n" + failed;
  return md;
}

nlohmann::ordered_json CompareData(const std::vector<CompareRow>& rows, const std::vector<std::string>& algorithms) {
  nlohmann::ordered_json j;
  j["format"] = "triflock-compare/1";
  j["algorithms"] = algorithms;
  // the charts, in the table's order: key, title, unit
  j["metrics"] = nlohmann::ordered_json::array();
  const std::vector<std::array<const char*, 3>> metrics = {
      {"success", "success", "share of runs"},    {"contacts", "contacts", "UAV–obstacle + UAV–UAV"},
      {"time_to_goal_s", "time to goal", "s"},    {"order", "order", "time average"},
      {"safety", "safety", "time average"},       {"union", "union", "time average"},
      {"fitness", "fitness", "Vásárhelyi"},       {"messages", "messages", "sent"}};
  for (const auto& [key, title, unit] : metrics) j["metrics"].push_back({{"key", key}, {"title", title}, {"unit", unit}});
  j["summary"] = nlohmann::ordered_json::array();
  for (const CompareSummary& s : SummarizeCompare(rows, algorithms)) {
    j["summary"].push_back({{"algorithm", s.algorithm},
                            {"runs", s.runs},
                            {"succeeded", s.succeeded},
                            {"errors", s.errors},
                            {"goal_reached", s.goal_reached},
                            {"uav_obstacle", s.uav_obstacle},
                            {"uav_uav", s.uav_uav},
                            {"runs_with_contacts", s.runs_with_contacts},
                            {"time_to_goal_s", OptJson(s.time_to_goal_s)},
                            {"order", OptJson(s.order)},
                            {"safety", OptJson(s.safety)},
                            {"union", OptJson(s.union_share)},
                            {"fitness", OptJson(s.fitness)},
                            {"messages", OptJson(s.messages_sent)}});
  }
  j["runs"] = nlohmann::ordered_json::array();
  for (const CompareRow& row : rows) {
    const SweepRow& r = row.run;
    const auto contacts = Contacts(r);
    nlohmann::ordered_json values;
    values["success"] = r.success ? 1 : 0;
    values["contacts"] = contacts ? nlohmann::ordered_json(*contacts) : nlohmann::ordered_json(nullptr);
    values["time_to_goal_s"] = OptJson(Micro(r.time_to_goal_s));
    values["order"] = OptJson(r.swarm[kOrder]);
    values["safety"] = OptJson(r.swarm[kSafety]);
    values["union"] = OptJson(r.swarm[kUnion]);
    values["fitness"] = OptJson(r.swarm[kFitness]);
    values["messages"] = r.messages_sent ? nlohmann::ordered_json(*r.messages_sent) : nlohmann::ordered_json(nullptr);
    j["runs"].push_back({{"scenario", r.scenario},
                         {"algorithm", r.algorithm},
                         {"seed", r.seed},
                         {"exit", r.exit},
                         {"success", r.success},
                         {"error", IsError(r)},
                         {"values", values},
                         {"report", row.report.empty() ? nlohmann::ordered_json(nullptr)
                                                       : nlohmann::ordered_json(row.report)}});
  }
  return j;
}

int RunCompare(const CompareOptions& options) {
  const std::vector<SweepRun> plan = PlanCompare(options);
  SweepOptions sweep;
  sweep.paths = options.paths;
  sweep.sets = options.sets;
  sweep.jobs = options.jobs;
  sweep.keep = SweepKeep::kAll;  // the page links every run's report
  sweep.out = options.out;
  sweep.binary = options.binary;
  sweep.progress = options.progress;
  sweep.command = "compare";
  PrepareSweepOutput(sweep);
  bool interrupted = false;
  const std::vector<SweepRow> flown = FlySweepRuns(sweep, plan, interrupted);

  std::vector<CompareRow> rows;
  for (const SweepRow& r : flown) {
    CompareRow row;
    row.run = r;
    SweepRun where;
    where.scenario = r.scenario;
    where.row_seed = r.seed;
    where.algorithm = r.algorithm;
    const fs::path report = fs::path("runs") / RunFolder(where) / "report.html";
    std::error_code ec;
    if (fs::is_regular_file(options.out / report, ec)) row.report = report.generic_string();
    rows.push_back(std::move(row));
  }
  WriteFileAtomic(options.out / "compare.csv", CompareCsv(rows));
  WriteFileAtomic(options.out / "compare.md", CompareMarkdown(rows, options.algorithms));
  WriteFileAtomic(options.out / "compare.html", CompareHtml(CompareData(rows, options.algorithms)));
  if (interrupted) return 130;
  const bool all_ok = std::all_of(rows.begin(), rows.end(), [](const CompareRow& r) { return r.run.success; });
  return all_ok ? 0 : 1;
}

}  // namespace triflock::io
