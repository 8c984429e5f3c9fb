#include "triflock/io/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "triflock/io/output_error.hpp"
#include "triflock/io/run_output.hpp"
#include "csv_lines.hpp"
#include "triflock/io/trajectory_file.hpp"
#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/config.hpp"

extern char** environ;

namespace triflock::io {
namespace {

namespace fs = std::filesystem;

// point budgets: figures stay quick to draw and SVGs stay a few MB, whatever the run's size
constexpr std::size_t kMaxTopViewPoints = 300'000;  // all paths together
constexpr std::size_t kMinTopViewPointsPerUav = 20;
constexpr std::size_t kMaxSeriesPoints = 20'000;  // per line against time

constexpr const char* kLeaderColor = "#d62728";
constexpr const char* kBothColor = "#e6a100";
constexpr const char* kFollowerColor = "#1f77b4";
constexpr const char* kObstacleColor = "#8a8f98";
constexpr const char* kLineColors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};

[[noreturn]] void Fail(const std::string& message) { throw std::runtime_error(message); }

// --- reading

std::vector<std::size_t> HeaderColumns(csv::Lines& csv, std::initializer_list<std::string_view> names) {
  if (!csv.Next()) csv.Error("empty file, expected a header line");
  std::vector<std::string_view> fields;
  csv::Split(csv.line, fields);
  std::vector<std::size_t> columns;
  for (std::string_view name : names) {
    const auto it = std::find(fields.begin(), fields.end(), name);
    if (it == fields.end()) csv.Error(fmt::format("header has no column '{}'", name));
    columns.push_back(static_cast<std::size_t>(it - fields.begin()));
  }
  return columns;
}

double Number(const csv::Lines& csv, const std::vector<std::string_view>& fields, std::size_t column,
              std::string_view name) {
  if (column >= fields.size()) csv.Error(fmt::format("missing field '{}'", name));
  const auto value = csv::ParseNumber(fields[column]);
  if (!value) csv.Error(fmt::format("field '{}' is not a number: '{}'", name, fields[column]));
  return *value;
}

struct Point {
  double t, x, y, z;
};

struct UavTrack {
  std::size_t count = 0;     // samples in the file
  int leader = -2;           // at the first sample; -2 = never seen
  bool has_followers = false;
  std::size_t stride = 1;    // kept for the top view: one sample in `stride`, and the last
  bool full = false;         // every sample kept (a UAV of the trajectory figure)
  std::vector<Point> points;
};

struct Trajectories {
  std::vector<UavTrack> uavs;  // by id
  std::size_t samples = 0;
};


// The figure's UAVs: the leader (UAV 0, else the lowest id) and the paper's two followers.
std::vector<int> FigureUavs(const Trajectories& run) {
  std::vector<int> present;
  for (std::size_t id = 0; id < run.uavs.size(); ++id) {
    if (run.uavs[id].count > 0) present.push_back(static_cast<int>(id));
  }
  if (present.empty()) return {};
  const auto is_follower = [&](int id) {
    return id >= 0 && static_cast<std::size_t>(id) < run.uavs.size() && run.uavs[id].count > 0 &&
           run.uavs[id].leader >= 0;
  };
  const int leader = run.uavs.size() > 0 && run.uavs[0].count > 0 ? 0 : present.front();
  std::vector<int> ids = {leader};
  if (is_follower(2) && is_follower(4)) {
    ids.push_back(2);
    ids.push_back(4);
  } else {
    for (int id : present) {
      if (ids.size() == 3) break;
      if (id != leader && is_follower(id)) ids.push_back(id);
    }
  }
  return ids;
}

// The trajectory, csv or HDF5, through the reader of trajectory_file.hpp.
Trajectories ReadTrajectories(const fs::path& path, std::vector<int>& figure_uavs) {
  Trajectories run;
  // pass 1: how many samples each UAV has, and who leads whom
  ReadTrajectory(path, [&](const TrajectoryRow& row) {
    const auto id = static_cast<std::size_t>(row.id);
    if (id >= run.uavs.size()) run.uavs.resize(id + 1);
    UavTrack& uav = run.uavs[id];
    if (uav.count++ == 0) uav.leader = row.leader;
    ++run.samples;
  });
  if (run.samples == 0) Fail(fmt::format("{}: no samples after the header", path.string()));
  std::size_t present = 0;
  for (UavTrack& uav : run.uavs) {
    if (uav.count == 0) continue;
    ++present;
    if (uav.leader >= 0 && static_cast<std::size_t>(uav.leader) < run.uavs.size()) {
      run.uavs[uav.leader].has_followers = true;
    }
  }
  const std::size_t per_uav = std::max(kMinTopViewPointsPerUav, kMaxTopViewPoints / present);
  for (UavTrack& uav : run.uavs) uav.stride = std::max<std::size_t>(1, (uav.count + per_uav - 1) / per_uav);
  figure_uavs = FigureUavs(run);
  for (int id : figure_uavs) {
    UavTrack& uav = run.uavs[id];
    uav.full = true;
    uav.stride = std::max<std::size_t>(1, (uav.count + kMaxSeriesPoints - 1) / kMaxSeriesPoints);
  }

  // pass 2: the samples kept
  std::vector<std::size_t> seen(run.uavs.size(), 0);
  ReadTrajectory(path, [&](const TrajectoryRow& row) {
    const auto id = static_cast<std::size_t>(row.id);
    if (id >= run.uavs.size()) Fail(fmt::format("{}: the file changed while it was read", path.string()));
    UavTrack& uav = run.uavs[id];
    const std::size_t k = seen[id]++;
    if (k % uav.stride != 0 && k + 1 != uav.count) return;
    uav.points.push_back({row.t, row.x, row.y, row.z});
  });
  return run;
}

struct SeriesRow {
  double t;
  double min_separation;  // NaN where undefined
  double error_rms;
  double error_max;
};

std::vector<SeriesRow> ReadTimeseries(const fs::path& path) {
  csv::Lines csv(path);
  const auto col = HeaderColumns(csv, {"t", "min_separation_m", "formation_error_rms_m", "formation_error_max_m"});
  std::vector<SeriesRow> rows;
  std::vector<std::string_view> fields;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto optional = [&](std::size_t column, std::string_view name) {
    if (column >= fields.size()) csv.Error(fmt::format("missing field '{}'", name));
    std::string_view text = fields[column];
    if (text.empty() || text == "null" || text == "nan" || text == "NaN") return nan;
    return Number(csv, fields, column, name);
  };
  while (csv.Next()) {
    csv::Split(csv.line, fields);
    rows.push_back({Number(csv, fields, col[0], "t"), optional(col[1], "min_separation_m"),
                    optional(col[2], "formation_error_rms_m"), optional(col[3], "formation_error_max_m")});
  }
  if (rows.empty()) csv.Error("no samples after the header");
  if (rows.size() <= kMaxSeriesPoints) return rows;
  // keep the extremes of each bucket: the smallest separation, the largest errors
  const std::size_t bucket = (rows.size() + kMaxSeriesPoints - 1) / kMaxSeriesPoints;
  std::vector<SeriesRow> kept;
  for (std::size_t begin = 0; begin < rows.size(); begin += bucket) {
    SeriesRow r = rows[begin];
    for (std::size_t i = begin + 1; i < std::min(rows.size(), begin + bucket); ++i) {
      if (std::isnan(r.min_separation) || rows[i].min_separation < r.min_separation) {
        r.min_separation = rows[i].min_separation;
      }
      r.error_rms = std::fmax(r.error_rms, rows[i].error_rms);
      r.error_max = std::fmax(r.error_max, rows[i].error_max);
    }
    kept.push_back(r);
  }
  return kept;
}

struct ScenarioInfo {
  std::string name;
  std::optional<sim::Box> arena;
  std::vector<sim::Box> obstacles;
  double radius = 0.1;
};

// The run's scenario.resolved.yaml through the scenario loader (its errors
// name the file, line, column and key); a folder without one is drawn without
// arena and obstacles, named after the folder.
ScenarioInfo ReadScenario(const fs::path& path) {
  ScenarioInfo info;
  info.name = path.parent_path().filename().string();
  std::error_code error;
  if (!fs::exists(path, error)) return info;
  const sim::WorldDef world = scenario::LoadScenarioFile(path);
  info.name = world.name;
  info.arena = sim::Box{world.arena.min, world.arena.max};
  info.obstacles = world.obstacles;
  info.radius = world.uav.radius;
  return info;
}

// --- writing

// A gnuplot single-quoted string: no escapes but '' for a quote; control characters become spaces.
std::string Quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "''";
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "'";
}

std::string QuotePath(const fs::path& path) { return Quote(std::string_view(path.string())); }

void WriteText(const fs::path& path, const std::string& text) { WriteFileAtomic(path, text); }

std::string FormatValue(double v) { return std::isnan(v) ? std::string("NaN") : fmt::format("{:.7g}", v); }

struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "triflock-plot-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw OutputError::FromErrno(pattern, "cannot create a temporary folder for gnuplot");
    path = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

std::optional<fs::path> FindProgram(const std::string& name) {
  const auto runnable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) {
    return runnable(name) ? std::optional<fs::path>(name) : std::nullopt;
  }
  const char* path_env = std::getenv("PATH");
  std::string_view dirs = path_env ? path_env : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const std::size_t colon = dirs.find(':');
    const std::string_view dir = dirs.substr(0, colon);
    const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / name;
    if (runnable(candidate)) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    dirs.remove_prefix(colon + 1);
  }
}

void RunGnuplot(const fs::path& program, const fs::path& script, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string arg0 = program.string();
  std::string arg1 = script.string();
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    Fail(fmt::format("cannot start {}: {}", program.string(), std::generic_category().message(spawned)));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) Fail(fmt::format("waiting for gnuplot: {}", std::generic_category().message(errno)));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::ifstream in(log);
  std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (output.size() > 4000) output = "..." + output.substr(output.size() - 4000);
  Fail(fmt::format("gnuplot failed ({}):\n{}",
                   WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                     : fmt::format("signal {}", WTERMSIG(status)),
                   output));
}

struct Figure {
  std::string name;
  int width, height;
  std::string body;  // gnuplot commands after `set terminal` and `set output`
};

std::string TerminalCommands(const std::string& kind, const Figure& figure, const fs::path& output) {
  std::string s = "reset\n";
  if (kind == "png") {
    s += fmt::format(
        "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {{\n"
        "  set terminal pngcairo size {0},{1} noenhanced font 'Sans,10' linewidth 1.2 background '#ffffff'\n"
        "}} else {{\n"
        "  set terminal png size {0},{1} noenhanced background '#ffffff'\n"
        "}}\n",
        figure.width, figure.height);
  } else {
    s += fmt::format("set terminal svg size {},{} noenhanced dynamic font 'Sans,10' background '#ffffff'\n",
                     figure.width, figure.height);
  }
  s += fmt::format("set output {}\n", QuotePath(output));
  return s;
}

std::string UavTitle(const Trajectories& run, int id) {
  const UavTrack& uav = run.uavs[id];
  const char* role = uav.leader >= 0 ? (uav.has_followers ? "leader and follower" : "follower") : "leader";
  return fmt::format("UAV {} ({})", id, role);
}

Figure TrajectoriesFigure(const Trajectories& run, const std::vector<int>& ids, const ScenarioInfo& info,
                          const fs::path& tmp) {
  std::string plots[3];
  const char* axes[] = {"x", "y", "z"};
  for (std::size_t j = 0; j < ids.size(); ++j) {
    const UavTrack& uav = run.uavs[ids[j]];
    std::string data;
    for (const Point& p : uav.points) {
      data += fmt::format("{} {} {} {}\n", FormatValue(p.t), FormatValue(p.x), FormatValue(p.y), FormatValue(p.z));
    }
    const fs::path file = tmp / fmt::format("uav{}.dat", ids[j]);
    WriteText(file, data);
    for (int a = 0; a < 3; ++a) {
      if (!plots[a].empty()) plots[a] += ", \\\n     ";
      plots[a] += fmt::format("{} using 1:{} with lines lw {} lc rgb '{}' title {}", QuotePath(file), a + 2,
                              j == 0 ? 2.2 : 1.6, kLineColors[j % 4], Quote(UavTitle(run, ids[j])));
    }
  }
  std::string body = fmt::format(
      "set multiplot layout 3,1 title {} font ',12'\n"
      "set grid lc rgb '#dddddd'\nset xlabel 't (s)'\nset key top right box opaque\n"
      "set lmargin 10\nset rmargin 4\nset offsets 0, 0, graph 0.12, graph 0.05\n",
      Quote(fmt::format("Trajectories: x, y, z against time (leader and two followers) - {}", info.name)));
  for (int a = 0; a < 3; ++a) {
    body += fmt::format("set ylabel '{} (m)'\n", axes[a]);
    if (a > 0) body += "unset key\n";
    body += "plot " + plots[a] + "\n";
  }
  body += "unset multiplot\n";
  return {"trajectories", 1000, 900, body};
}

Figure TopViewFigure(const Trajectories& run, const ScenarioInfo& info, const fs::path& tmp) {
  std::string by_role[3];  // leader, both, follower
  std::string starts;
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  std::size_t uav_count = 0;
  for (const UavTrack& uav : run.uavs) {
    if (uav.points.empty()) continue;
    ++uav_count;
    const int role = uav.leader < 0 ? 0 : uav.has_followers ? 1 : 2;
    std::string& out = by_role[role];
    for (const Point& p : uav.points) {
      out += fmt::format("{} {}\n", FormatValue(p.x), FormatValue(p.y));
      lo[0] = std::min(lo[0], p.x);
      lo[1] = std::min(lo[1], p.y);
      hi[0] = std::max(hi[0], p.x);
      hi[1] = std::max(hi[1], p.y);
    }
    out += "\n";  // a blank line ends one path
    starts += fmt::format("{} {}\n", FormatValue(uav.points.front().x), FormatValue(uav.points.front().y));
  }
  if (info.arena) {
    lo[0] = std::min(lo[0], info.arena->min[0]);
    lo[1] = std::min(lo[1], info.arena->min[1]);
    hi[0] = std::max(hi[0], info.arena->max[0]);
    hi[1] = std::max(hi[1], info.arena->max[1]);
  }
  const double pad = 0.02 * std::max({hi[0] - lo[0], hi[1] - lo[1], 1.0});
  std::string body = fmt::format(
      "set title {} font ',12'\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\n"
      "set grid lc rgb '#e4e4e4'\nset key outside right top\n"
      "set xrange [{}:{}]\nset yrange [{}:{}]\n",
      Quote(fmt::format("Top view: paths of {} UAVs with the obstacles - {}", uav_count, info.name)),
      FormatValue(lo[0] - pad), FormatValue(hi[0] + pad), FormatValue(lo[1] - pad), FormatValue(hi[1] + pad));
  if (info.arena) {
    body += fmt::format("set object 1 rectangle from {},{} to {},{} fillstyle empty border lc rgb '#444444' lw 1.5 back\n",
                        FormatValue(info.arena->min[0]), FormatValue(info.arena->min[1]),
                        FormatValue(info.arena->max[0]), FormatValue(info.arena->max[1]));
  }
  std::vector<std::string> plots;
  if (!info.obstacles.empty()) {
    std::string data;
    for (const sim::Box& b : info.obstacles) {
      data += fmt::format("{} {} {} {}\n", FormatValue((b.min[0] + b.max[0]) / 2), FormatValue((b.min[1] + b.max[1]) / 2),
                          FormatValue((b.max[0] - b.min[0]) / 2), FormatValue((b.max[1] - b.min[1]) / 2));
    }
    WriteText(tmp / "obstacles.dat", data);
    plots.push_back(fmt::format("{} using 1:2:3:4 with boxxyerror fillstyle solid 0.55 noborder lc rgb '{}' title 'obstacles'",
                                QuotePath(tmp / "obstacles.dat"), kObstacleColor));
  }
  const char* names[] = {"leader", "leader and follower", "follower"};
  const char* colors[] = {kLeaderColor, kBothColor, kFollowerColor};
  const double widths[] = {2.0, 1.2, 1.0};
  for (int role : {2, 1, 0}) {
    if (by_role[role].empty()) continue;
    const fs::path file = tmp / fmt::format("paths{}.dat", role);
    WriteText(file, by_role[role]);
    plots.push_back(fmt::format("{} using 1:2 with lines lw {} lc rgb '{}' title '{}'", QuotePath(file), widths[role],
                                colors[role], names[role]));
  }
  WriteText(tmp / "starts.dat", starts);
  plots.push_back(fmt::format("{} using 1:2 with points pt 7 ps 0.5 lc rgb '#222222' title 'start'", QuotePath(tmp / "starts.dat")));
  body += "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) body += (i ? ", \\\n     " : "") + plots[i];
  body += "\n";
  const double aspect = (hi[1] - lo[1] + 2 * pad) / std::max(1e-9, hi[0] - lo[0] + 2 * pad);
  const int height = static_cast<int>(std::clamp(1000.0 * aspect + 140.0, 420.0, 1200.0));
  return {"topview", 1200, height, body};
}

Figure SeparationFigure(const std::vector<SeriesRow>& rows, const ScenarioInfo& info, const fs::path& tmp) {
  std::string data;
  bool any_separation = false;
  for (const SeriesRow& r : rows) {
    any_separation = any_separation || !std::isnan(r.min_separation);
    data += fmt::format("{} {} {} {}\n", FormatValue(r.t), FormatValue(r.min_separation), FormatValue(r.error_rms),
                        FormatValue(r.error_max));
  }
  const fs::path file = tmp / "timeseries.dat";
  WriteText(file, data);
  std::string body = fmt::format(
      "set multiplot layout 2,1 title {} font ',12'\n"
      "set grid lc rgb '#dddddd'\nset xlabel 't (s)'\nset key top right box opaque\nset lmargin 10\nset rmargin 4\n"
      "set offsets 0, 0, graph 0.15, 0\n"
      "set yrange [0:*]\n",
      Quote(fmt::format("Minimum separation and formation error - {}", info.name)));
  body += "set ylabel 'min separation (m)'\n";
  if (any_separation) {
    body += fmt::format(
        "plot {0} using 1:2 with lines lw 1.6 lc rgb '#1f77b4' title 'minimum separation', \\\n"
        "     {1} with lines dt 2 lw 1.2 lc rgb '#d62728' title 'contact (2 x radius = {1} m)'\n",
        QuotePath(file), FormatValue(2 * info.radius));
  } else {
    body += "set label 1 'no two UAVs were close enough to measure' at graph 0.5, graph 0.5 center\n"
            "set xrange [*:*]\nplot " + QuotePath(file) + " using 1:(0) with lines lc rgb '#ffffff' notitle\nunset label 1\n";
  }
  body += fmt::format(
      "set ylabel 'formation error (m)'\n"
      "plot {0} using 1:3 with lines lw 1.6 lc rgb '#2ca02c' title 'rms over followers', \\\n"
      "     {0} using 1:4 with lines lw 1.0 lc rgb '#9467bd' title 'max'\n"
      "unset multiplot\n",
      QuotePath(file));
  return {"separation", 1000, 700, body};
}

}  // namespace

std::vector<fs::path> PlotRun(const fs::path& run_dir) {
  const char* override_program = std::getenv("TRIFLOCK_GNUPLOT");
  const std::string program_name = override_program && *override_program ? override_program : "gnuplot";
  const std::optional<fs::path> program = FindProgram(program_name);
  if (!program) {
    Fail(fmt::format("gnuplot not found ({}): install Debian's gnuplot-nox (apt-get install gnuplot-nox)",
                     override_program && *override_program ? "TRIFLOCK_GNUPLOT=" + program_name : "not on PATH"));
  }
  if (!fs::is_directory(run_dir)) Fail(fmt::format("{}: not a folder", run_dir.string()));

  std::vector<int> figure_uavs;
  const Trajectories run = ReadTrajectories(FindTrajectory(run_dir), figure_uavs);
  const std::vector<SeriesRow> series = ReadTimeseries(run_dir / "timeseries.csv");
  const ScenarioInfo info = ReadScenario(run_dir / "scenario.resolved.yaml");

  TempDir tmp;
  const Figure figures[] = {TrajectoriesFigure(run, figure_uavs, info, tmp.path), TopViewFigure(run, info, tmp.path),
                            SeparationFigure(series, info, tmp.path)};

  // gnuplot writes beside the final files under temporary names; they are renamed once all are drawn
  std::string script = "set encoding utf8\n";
  std::vector<std::pair<fs::path, fs::path>> outputs;  // partial, final
  const std::string suffix = fmt::format(".partial-{}", getpid());
  for (const Figure& figure : figures) {
    for (const std::string kind : {"png", "svg"}) {
      const fs::path final_path = run_dir / fmt::format("{}.{}", figure.name, kind);
      const fs::path partial = run_dir / fmt::format(".{}.{}{}", figure.name, kind, suffix);
      outputs.emplace_back(partial, final_path);
      script += TerminalCommands(kind, figure, partial) + figure.body + "unset output\n";
    }
  }
  const fs::path script_path = tmp.path / "figures.gp";
  WriteText(script_path, script);
  try {
    // gnuplot only warns when it cannot open an output: create each one first, so
    // that a folder that cannot be written says so (and exits 3) before it draws
    for (const auto& output : outputs) {
      const int fd = ::open(output.first.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0) throw OutputError::FromErrno(output.first);
      ::close(fd);
    }
    RunGnuplot(*program, script_path, tmp.path / "gnuplot.log");
    for (const auto& [partial, final_path] : outputs) {
      std::error_code error;
      if (fs::file_size(partial, error) == 0 || error) {
        Fail(fmt::format("gnuplot wrote no {}", final_path.string()));
      }
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& output : outputs) fs::remove(output.first, ignored);
    throw;
  }
  std::vector<fs::path> written;
  for (const auto& [partial, final_path] : outputs) {
    std::error_code error;
    fs::rename(partial, final_path, error);
    if (error) throw OutputError(final_path, error, "cannot rename into place");
    written.push_back(final_path);
  }
  return written;
}

}  // namespace triflock::io
