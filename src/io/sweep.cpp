// `triflock sweep` (docs/worlds.md, "Sweeps").
#include "triflock/io/sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "sweep_fields.hpp"
#include "triflock/io/output_error.hpp"
#include "triflock/io/run_output.hpp"
#include "triflock/io/trajectory_file.hpp"
#include "triflock/scenario/scenario.hpp"

extern char** environ;

namespace triflock::io {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

using namespace sweep_fields;

std::atomic<int> g_sweep_signal{0};
extern "C" void OnSweepSignal(int sig) { g_sweep_signal.store(sig); }

std::uint64_t ParseU64(std::string_view s, std::string_view what) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    throw std::invalid_argument(fmt::format("{}: '{}' is not a non-negative integer", what, s));
  }
  return v;
}

nlohmann::ordered_json Totals(const std::vector<const SweepRow*>& rows) {
  nlohmann::ordered_json j;
  std::int64_t ok = 0, obstacle = 0, uav = 0, with_contacts = 0, goal = 0;
  std::int64_t not_reached = 0, short_of_goal = 0, contacts_only = 0, errors = 0;
  std::map<int, std::int64_t> exits;
  std::vector<double> ratios;
  for (const SweepRow* r : rows) {
    ++exits[r->exit];
    if (r->success) ++ok;
    const std::int64_t o = r->uav_obstacle.value_or(0), u = r->uav_uav.value_or(0);
    obstacle += o;
    uav += u;
    if (o + u > 0) ++with_contacts;
    if (r->time_to_goal_s) ++goal;
    switch (FailureOf(*r)) {
      case SweepFailure::kNone: break;
      case SweepFailure::kError: ++errors; break;
      case SweepFailure::kTeamGoalNotReached: ++not_reached; break;
      case SweepFailure::kUavsShortOfGoal: ++short_of_goal; break;
      case SweepFailure::kContactsOnly: ++contacts_only; break;
    }
    if (const auto ratio = r->PathRatio()) ratios.push_back(*ratio);
  }
  const auto n = static_cast<std::int64_t>(rows.size());
  j["runs"] = n;
  j["succeeded"] = ok;
  j["success_rate"] = n > 0 ? static_cast<double>(ok) / static_cast<double>(n) : 0.0;
  j["team_goal_reached"] = goal;
  nlohmann::ordered_json codes = nlohmann::ordered_json::object();
  for (const auto& [code, count] : exits) codes[std::to_string(code)] = count;
  j["exit_codes"] = codes;
  // each failed run under its first cause in this order
  j["failures"] = {{"error", errors},
                   {"team_goal_not_reached", not_reached},
                   {"uavs_short_of_goal", short_of_goal},
                   {"contacts_only", contacts_only}};
  j["contacts"] = {{"uav_obstacle", obstacle}, {"uav_uav", uav}, {"runs_with_contacts", with_contacts}};
  std::sort(ratios.begin(), ratios.end());
  nlohmann::ordered_json pr;
  pr["runs"] = ratios.size();
  if (ratios.empty()) {
    pr["median"] = nullptr;
    pr["p90"] = nullptr;
    pr["max"] = nullptr;
  } else {
    pr["median"] = Median(ratios);
    pr["p90"] = Percentile(ratios, 0.9);
    pr["max"] = ratios.back();
  }
  j["path_ratio"] = pr;
  return j;
}

class Progress {
 public:
  Progress(bool enabled, std::size_t total) : enabled_(enabled), total_(total), start_(Clock::now()) {}
  void Done(bool failed) {
    std::lock_guard lock(mutex_);
    ++done_;
    if (failed) ++failed_;
    if (!enabled_) return;
    const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
    const double frac = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
    const int width = 30;
    const int filled = static_cast<int>(frac * width);
    const double eta = done_ > 0 ? wall / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0.0;
    std::fprintf(stderr, "\r[%s%s] %zu / %zu runs, %zu failed, %6.0f s, ETA %6.0f s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done_, total_, failed_, wall,
                 eta);
    std::fflush(stderr);
  }
  void Finish() {
    if (enabled_) std::fprintf(stderr, "\r%*s\r", 100, "");
  }

 private:
  std::mutex mutex_;
  bool enabled_;
  std::size_t total_;
  std::size_t done_ = 0, failed_ = 0;
  Clock::time_point start_;
};

// A row with only what the plan knows (a run that wrote nothing).
SweepRow PlannedRow(const SweepRun& job) {
  SweepRow row;
  row.scenario = job.scenario;
  row.algorithm = job.algorithm;
  row.seed = job.row_seed;
  row.uavs_declared = job.uavs;
  row.optimum_m = job.optimum_m;
  return row;
}

// Flies one job in a child process; fills the row from its run folder.
SweepRow Fly(const SweepOptions& options, const SweepRun& job) {
  SweepRow row = PlannedRow(job);
  const fs::path dir = options.out / "runs" / RunFolder(job);
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);

  std::vector<std::string> args{options.binary.string(), "run", job.file.string(), "-o", dir.string(), "-q",
                                "--threads", "1"};
  if (job.seed) {
    args.push_back("--seed");
    args.push_back(std::to_string(*job.seed));
  }
  for (const std::string& s : options.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  if (!job.algorithm.empty()) {
    args.push_back("--set");
    args.push_back("swarm.algorithm=" + job.algorithm);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const std::string log = (dir / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const auto start = Clock::now();
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    row.exit = 127;
  } else {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    row.exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  row.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();

  std::ifstream metrics_in(dir / "metrics.json");
  if (metrics_in) {
    try {
      const auto m = nlohmann::json::parse(metrics_in);
      auto number = [](const nlohmann::json& v) -> std::optional<double> {
        return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
      };
      row.uav_count = m.at("uav_count").get<int>();
      row.goals_reached = m.at("goals_reached").get<int>();
      row.uav_obstacle = m.at("collisions").at("uav_obstacle").get<std::int64_t>();
      row.uav_uav = m.at("collisions").at("uav_uav").get<std::int64_t>();
      row.messages_sent = m.at("messages").at("sent").get<std::int64_t>();
      row.time_to_goal_s = number(m.at("time_to_goal_s"));
      row.completion_time_s = number(m.at("completion_time_s"));
      row.success = row.exit == 0 && m.at("success").get<bool>();
      if (const auto swarm = m.find("swarm"); swarm != m.end()) {
        for (std::size_t k = 0; k < kSwarmMetricNames.size(); ++k) {
          if (const auto v = swarm->find(std::string(kSwarmMetricNames[k])); v != swarm->end()) row.swarm[k] = number(*v);
        }
      }
      if (row.time_to_goal_s) {
        // the run's trajectory, csv or HDF5 (none: no path length)
        const bool csv = fs::exists(dir / kTrajectoryCsv, ec);
        row.leader_path_m = LeaderPathLength(dir / (csv ? kTrajectoryCsv : kTrajectoryH5), *row.time_to_goal_s);
      }
    } catch (const std::exception&) {
      row.success = false;
    }
  }
  const bool keep = options.keep == SweepKeep::kAll || (options.keep == SweepKeep::kFailed && !row.success);
  if (!keep) fs::remove_all(dir, ec);
  return row;
}

}  // namespace

SweepFailure FailureOf(const SweepRow& r) {
  if (r.success) return SweepFailure::kNone;
  if ((r.exit != 0 && r.exit != 1) || !r.uav_count) return SweepFailure::kError;
  if (!r.time_to_goal_s) return SweepFailure::kTeamGoalNotReached;
  if (!r.completion_time_s) return SweepFailure::kUavsShortOfGoal;
  return SweepFailure::kContactsOnly;
}

fs::path RunFolder(const SweepRun& run) {
  const fs::path name = fmt::format("{}-s{}", run.scenario, run.row_seed);
  return run.algorithm.empty() ? name : fs::path(run.algorithm) / name;
}

std::optional<double> SweepRow::PathRatio() const {
  if (!leader_path_m || !optimum_m || !(*optimum_m > 0)) return std::nullopt;
  return *leader_path_m / *optimum_m;
}

std::pair<std::uint64_t, std::uint64_t> ParseSeedRange(std::string_view text) {
  const auto dots = text.find("..");
  if (dots == std::string_view::npos) {
    const std::uint64_t s = ParseU64(text, "--seeds");
    return {s, s};
  }
  const std::uint64_t a = ParseU64(text.substr(0, dots), "--seeds");
  const std::uint64_t b = ParseU64(text.substr(dots + 2), "--seeds");
  if (b < a) throw std::invalid_argument(fmt::format("--seeds: {}..{} is an empty range", a, b));
  if (b - a >= 1000000) throw std::invalid_argument("--seeds: more than a million seeds");
  return {a, b};
}

SweepKeep ParseSweepKeep(std::string_view text) {
  if (text == "none") return SweepKeep::kNone;
  if (text == "failed") return SweepKeep::kFailed;
  if (text == "all") return SweepKeep::kAll;
  throw std::invalid_argument(fmt::format("--keep: '{}' is not none, failed or all", text));
}

std::optional<double> LeaderPathLength(const fs::path& trajectory_csv, double until_s) {
  if (trajectory_csv.extension() == ".h5") {
    std::error_code ec;
    if (!fs::exists(trajectory_csv, ec)) return std::nullopt;
    double length = 0.0;
    bool have = false;
    bool past = false;
    double px = 0, py = 0, pz = 0;
    try {
      ReadTrajectory(trajectory_csv, [&](const TrajectoryRow& r) {
        if (r.id != 0 || past) return;
        if (r.t > until_s + 1e-9) {
          past = true;
          return;
        }
        if (have) length += std::sqrt((r.x - px) * (r.x - px) + (r.y - py) * (r.y - py) + (r.z - pz) * (r.z - pz));
        px = r.x;
        py = r.y;
        pz = r.z;
        have = true;
      });
    } catch (const std::runtime_error&) {
      return std::nullopt;
    }
    return length;
  }
  std::ifstream in(trajectory_csv);
  if (!in) return std::nullopt;
  std::string line;
  std::getline(in, line);  // header
  double length = 0.0;
  bool have = false;
  double px = 0, py = 0, pz = 0;
  while (std::getline(in, line)) {
    // t,id,x,y,z,...: only id 0
    const auto c1 = line.find(',');
    if (c1 == std::string::npos || line.compare(c1 + 1, 2, "0,") != 0) continue;
    double v[4];
    const char* p = line.data();
    const char* end = line.data() + line.size();
    int field = 0;
    bool ok = true;
    for (int f = 0; f < 5 && ok; ++f) {
      const char* comma = std::find(p, end, ',');
      if (f != 1) {
        ok = std::from_chars(p, comma, v[field]).ec == std::errc();
        ++field;
      }
      p = comma == end ? end : comma + 1;
    }
    if (!ok) continue;
    if (v[0] > until_s + 1e-9) break;
    if (have) length += std::sqrt((v[1] - px) * (v[1] - px) + (v[2] - py) * (v[2] - py) + (v[3] - pz) * (v[3] - pz));
    px = v[1];
    py = v[2];
    pz = v[3];
    have = true;
  }
  return length;
}

std::map<std::string, double> ReadWorldsCsv(const fs::path& folder) {
  std::map<std::string, double> out;
  std::ifstream in(folder / "worlds.csv");
  if (!in) return out;
  std::string line;
  std::getline(in, line);
  if (line.rfind("name,uavs,kind,optimum_m", 0) != 0) return out;
  while (std::getline(in, line)) {
    const auto first = line.find(',');
    const auto last = line.rfind(',');
    if (first == std::string::npos || last == first) continue;
    double v = 0;
    if (std::from_chars(line.data() + last + 1, line.data() + line.size(), v).ec == std::errc()) {
      out[line.substr(0, first)] = v;
    }
  }
  return out;
}

std::string SweepCsv(const std::vector<SweepRow>& rows) {
  std::string csv(kSweepCsvHeader);
  csv += '\n';
  for (const SweepRow& r : rows) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3f}\n", r.scenario, r.seed, r.exit,
                       r.success ? 1 : 0, OptInt(r.uav_count), OptInt(r.goals_reached), OptInt(r.uav_obstacle),
                       OptInt(r.uav_uav), Opt(Micro(r.time_to_goal_s)), Opt(Micro(r.completion_time_s)),
                       Opt(r.leader_path_m, "{:.3f}"), Opt(r.optimum_m), Opt(r.PathRatio(), "{:.4f}"),
                       OptInt(r.messages_sent), r.wall_time_s);
  }
  return csv;
}

nlohmann::ordered_json SweepSummary(const std::vector<SweepRow>& rows) {
  std::vector<const SweepRow*> all;
  std::map<int, std::vector<const SweepRow*>> by_size;
  for (const SweepRow& r : rows) {
    all.push_back(&r);
    by_size[r.uav_count.value_or(r.uavs_declared)].push_back(&r);
  }
  nlohmann::ordered_json j = Totals(all);
  nlohmann::ordered_json sizes = nlohmann::ordered_json::object();
  for (const auto& [n, list] : by_size) sizes[std::to_string(n)] = Totals(list);
  j["by_uavs"] = sizes;
  return j;
}

std::vector<SweepRun> PlanSweep(const SweepOptions& options) {
  if (options.paths.empty()) throw std::invalid_argument(options.command + ": no scenarios given");
  if (options.out.empty()) throw std::invalid_argument(options.command + ": no output folder (-o)");
  // the scenarios, in order; each loaded once to check it before anything flies
  std::vector<SweepRun> jobs;
  std::set<std::string> names;
  std::map<fs::path, std::map<std::string, double>> optima;
  auto add = [&](const fs::path& file) {
    const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    if (!optima.count(folder)) optima[folder] = ReadWorldsCsv(folder);
    scenario::LoadOptions load;
    load.overrides = options.sets;
    const auto def = scenario::LoadScenarioFile(file, load);
    const std::string stem = file.stem().string();
    if (!names.insert(stem).second) {
      throw std::invalid_argument(fmt::format("{}: two scenarios named {} (run folders would clash)", options.command, stem));
    }
    SweepRun base;
    base.file = file;
    base.scenario = stem;
    base.uavs = def.swarm.count;
    const auto& table = optima[folder];
    if (const auto it = table.find(stem); it != table.end()) base.optimum_m = it->second;
    if (!options.seeds) {
      base.row_seed = def.seed;
      jobs.push_back(base);
      return;
    }
    for (std::uint64_t s = options.seeds->first;; ++s) {
      SweepRun j = base;
      j.seed = s;
      j.row_seed = s;
      jobs.push_back(j);
      if (s == options.seeds->second) break;
    }
  };
  for (const std::string& p : options.paths) {
    const fs::path path(p);
    if (fs::is_directory(path)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(path)) {
        if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      if (files.empty()) throw std::invalid_argument(fmt::format("{}: {}: no *.yaml files", options.command, p));
      for (const fs::path& f : files) add(f);
    } else if (fs::exists(path)) {
      add(path);
    } else {
      throw std::invalid_argument(fmt::format("{}: {}: no such file or folder", options.command, p));
    }
  }
  return jobs;
}

SweepRow FlySweepRun(const SweepOptions& options, const SweepRun& run) {
  try {
    return Fly(options, run);
  } catch (const std::exception& e) {  // the folder could not be made or read: a failed row
    std::fprintf(stderr, "%s: %s\n", run.scenario.c_str(), e.what());
    return PlannedRow(run);
  }
}

void PrepareSweepOutput(const SweepOptions& options) {
  std::error_code ec;
  fs::create_directories(options.out / "runs", ec);
  if (ec) throw OutputError(options.out / "runs", ec, "cannot create");
}

int FinishSweep(const SweepOptions& options, const std::vector<SweepRow>& rows, bool interrupted) {
  WriteFileAtomic(options.out / "sweep.csv", SweepCsv(rows));
  WriteFileAtomic(options.out / "summary.json", SweepSummary(rows).dump(2) + "\n");
  if (options.keep != SweepKeep::kAll) {
    std::error_code ec;
    fs::remove(options.out / "runs", ec);  // only when empty
  }
  if (interrupted) return 130;
  const bool all_ok = std::all_of(rows.begin(), rows.end(), [](const SweepRow& r) { return r.success; });
  return all_ok ? 0 : 1;
}

std::vector<SweepRow> FlySweepRuns(const SweepOptions& options, const std::vector<SweepRun>& runs,
                                   bool& interrupted) {
  std::vector<SweepRow> done;
  if (runs.empty()) {
    interrupted = false;
    return done;
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const auto workers = static_cast<std::size_t>(std::clamp<int>(options.jobs > 0 ? options.jobs : static_cast<int>(cores),
                                                                 1, static_cast<int>(runs.size())));
  g_sweep_signal.store(0);
  auto old_int = std::signal(SIGINT, OnSweepSignal);
  auto old_term = std::signal(SIGTERM, OnSweepSignal);
  std::vector<std::optional<SweepRow>> rows(runs.size());
  std::atomic<std::size_t> next{0};
  Progress progress(options.progress, runs.size());
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (;;) {
        if (g_sweep_signal.load() != 0) return;
        const std::size_t k = next.fetch_add(1);
        if (k >= runs.size()) return;
        rows[k] = FlySweepRun(options, runs[k]);
        progress.Done(!rows[k]->success);
      }
    });
  }
  for (std::thread& t : pool) t.join();
  progress.Finish();
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);

  for (auto& r : rows) {
    if (r) done.push_back(std::move(*r));
  }
  interrupted = g_sweep_signal.load() != 0;
  return done;
}

int RunSweep(const SweepOptions& options) {
  const std::vector<SweepRun> jobs = PlanSweep(options);
  PrepareSweepOutput(options);
  bool interrupted = false;
  const std::vector<SweepRow> done = FlySweepRuns(options, jobs, interrupted);
  return FinishSweep(options, done, interrupted);
}

}  // namespace triflock::io
