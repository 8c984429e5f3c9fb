// triflock: the command line (README, "The command line"). Parses arguments and calls the
// library; nothing else lives here.
//
// Exit status (README, "Exit status"): 0 mission accomplished (or the command
// did its work), 1 the run finished but the mission failed, 2 bad input or
// usage, 3 an output could not be written, 130 interrupted.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "triflock/io/bench.hpp"
#include "triflock/io/compare.hpp"
#include "triflock/io/output_error.hpp"
#include "triflock/io/plot.hpp"
#include "triflock/io/run_output.hpp"
#include "triflock/io/sweep.hpp"
#ifdef TRIFLOCK_HAVE_MPI
#include "triflock/mpi/sweep.hpp"
#endif
#include "triflock/scenario/scenario.hpp"
#include "triflock/scenario/worlds.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"
#include "triflock/trace/trace.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kExitAccomplished = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitCannotWrite = 3;
constexpr int kExitInterrupted = 130;

std::atomic<int> g_signal{0};  // the one process-wide flag a signal handler may touch
extern "C" void OnSignal(int sig) { g_signal.store(sig); }

struct RunArgs {
  std::string scenario;
  std::string out_dir;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
  std::string trace;  // --trace FILE: every controller tick (docs/onboard.md)
};

// A trace's bytes into its file, written whole or not at all (io::AtomicFile).
class TraceFileSink final : public triflock::sim::TraceSink {
 public:
  explicit TraceFileSink(const fs::path& path) : file_(path) {}
  void Write(const std::uint8_t* bytes, std::size_t n) override {
    file_.Write(std::string_view(reinterpret_cast<const char*>(bytes), n));
  }
  void Commit() { file_.Commit(); }

 private:
  triflock::io::AtomicFile file_;
};

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), start_(Clock::now()) {}
  void Update(double sim_t, double max_t) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double speed = wall > 0 ? sim_t / wall : 0.0;
    const double frac = max_t > 0 ? sim_t / max_t : 1.0;
    const int width = 30;
    const int filled = static_cast<int>(frac * width);
    const double eta = speed > 0 ? (max_t - sim_t) / speed : 0.0;
    std::fprintf(stderr, "\r[%s%s] %6.1f / %.0f s  %7.0fx real time  ETA %5.1f s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), sim_t, max_t, speed, eta);
    std::fflush(stderr);
  }
  void Done() {
    if (enabled_) std::fprintf(stderr, "\r%*s\r", 90, "");
  }

 private:
  bool enabled_;
  Clock::time_point start_;
  Clock::time_point last_{};
};

int Run(const RunArgs& args) {
  triflock::scenario::LoadOptions options;
  options.overrides = args.sets;
  options.seed = args.seed;
  const triflock::sim::WorldDef def = triflock::scenario::LoadScenarioFile(args.scenario, options);
  if (!args.trace.empty() && def.swarm.algorithm != triflock::sim::SwarmAlgorithm::kEpbha) {
    std::fprintf(stderr, "error: --trace records EPBHA's controller ticks; this scenario flies swarm.algorithm %s\n",
                 triflock::sim::SwarmAlgorithmName(def.swarm.algorithm));
    return kExitBadInput;
  }
  const triflock::sim::World world = triflock::sim::BuildWorld(def);
  const fs::path dir = args.out_dir.empty() ? fs::path("runs") / def.name : fs::path(args.out_dir);
  triflock::io::PrepareRunFolder(dir);  // a folder reused from an earlier run must not keep its old results

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const auto start = Clock::now();
  // a trace records the ticks in UAV order: one thread
  std::unique_ptr<TraceFileSink> trace_file;
  std::unique_ptr<triflock::sim::TraceRecorder> trace;
  if (!args.trace.empty()) {
    trace_file = std::make_unique<TraceFileSink>(args.trace);
    trace = std::make_unique<triflock::sim::TraceRecorder>(trace_file.get());
  }
  triflock::sim::Simulation sim(world, trace ? 1 : args.threads, triflock::sim::MakeSwarmController(world, trace.get()));
  triflock::io::RunRecorder recorder(dir, triflock::scenario::ResolvedYaml(def), def.output);
  Progress progress(!args.quiet && isatty(STDERR_FILENO));
  recorder.Record(sim);
  bool interrupted = false;
  while (!sim.Finished()) {
    if (g_signal.load() != 0) {
      interrupted = true;
      break;
    }
    sim.Step();
    recorder.Record(sim);
    progress.Update(sim.time(), def.sim.max_time);
  }
  progress.Done();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  recorder.Finish(sim, wall, interrupted);
  if (trace) {
    trace->End();
    trace_file->Commit();
  }
  const auto m = sim.metrics();
  if (!args.quiet) {
    // planning with memory: the UAVs whose goal was proved unreachable, on the same line
    std::string unreachable;
    for (std::int32_t id : m.unreachable) unreachable += (unreachable.empty() ? "" : ", ") + std::to_string(id);
    if (!unreachable.empty()) unreachable = ", goal unreachable for UAV " + unreachable;
    std::fprintf(stderr, "%s: %s in %.2f s simulated (%.3f s wall), %d UAVs, collisions %lld/%lld%s -> %s\n",
                 def.name.c_str(), interrupted ? "interrupted" : (m.success ? "mission accomplished" : "mission failed"),
                 m.sim_time_s, wall, m.uav_count, static_cast<long long>(m.collisions_uav_obstacle),
                 static_cast<long long>(m.collisions_uav_uav), unreachable.c_str(), dir.string().c_str());
  }
  if (interrupted) return kExitInterrupted;
  return m.success ? kExitAccomplished : kExitFailed;
}

// `triflock replay TRACE`: the host's replayer (docs/onboard.md).
int Replay(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) {
    std::fprintf(stderr, "%s: cannot open: %s\n", path.c_str(), std::strerror(errno));
    return kExitBadInput;
  }
  // the arena: every UAV's records and map (the header says how many and how large)
  std::uint8_t header[20] = {};
  const std::size_t got = std::fread(header, 1, sizeof header, file);
  std::rewind(file);
  const auto count = got == sizeof header ? triflock::trace::DecodeField<std::uint32_t>(header + 12) : 0u;
  const auto words = got == sizeof header ? triflock::trace::DecodeField<std::uint32_t>(header + 16) : 0u;
  std::vector<std::uint8_t> arena((std::size_t{1} << 20) + std::size_t{count} * (std::size_t{words} * 2 + 4096));
  triflock::trace::Source source;
  source.read = [](void* context, std::uint8_t* buffer, std::size_t n) {
    return std::fread(buffer, 1, n, static_cast<std::FILE*>(context));
  };
  source.context = file;
  const triflock::trace::ReplayResult r = triflock::trace::Replay(source, arena.data(), arena.size(), {});
  std::fclose(file);
  switch (r.status) {
    case triflock::trace::ReplayStatus::kIdentical:
      std::printf("%s: identical: %llu ticks, %llu decisions, %u UAVs\n", path.c_str(),
                  static_cast<unsigned long long>(r.tick), static_cast<unsigned long long>(r.decisions), r.uavs);
      return kExitAccomplished;
    case triflock::trace::ReplayStatus::kMismatch:
      std::printf("%s: mismatch: UAV %u, tick %llu (its decision %llu), field %s\n", path.c_str(), r.uav,
                  static_cast<unsigned long long>(r.tick), static_cast<unsigned long long>(r.decision), r.field);
      return kExitFailed;
    case triflock::trace::ReplayStatus::kNoMemory:
      std::fprintf(stderr, "%s: too large to replay\n", path.c_str());
      return kExitBadInput;
    case triflock::trace::ReplayStatus::kBadTrace: break;
  }
  std::fprintf(stderr, "%s: not a triflock trace (version %u): %s\n", path.c_str(), triflock::trace::kVersion,
               r.field ? r.field : "?");
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"triflock: exploration-priority flocking of UAV swarms in triangular formations"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "triflock 0.1.0");

  RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "fly a scenario and write its run folder");
  run_cmd->add_option("scenario", run.scenario, "scenario file (format triflock/1)")->required();
  run_cmd->add_option("-o,--out", run.out_dir, "output folder (default runs/<scenario name>)");
  run_cmd->add_option("--seed", run.seed, "override the scenario's seed");
  run_cmd->add_option("--set", run.sets, "override a value: key.path=value (repeatable)");
  run_cmd->add_option("--threads", run.threads, "worker threads (0 = all cores)")->check(CLI::NonNegativeNumber);
  run_cmd->add_flag("-q,--quiet", run.quiet, "no progress bar or summary");
  run_cmd->add_option("--trace", run.trace, "record every controller tick into this file (docs/onboard.md; one thread)");

  std::string validate_path;
  std::vector<std::string> validate_sets;
  auto* validate_cmd = app.add_subcommand("validate", "check a scenario: one line, its summary or its first error");
  validate_cmd->add_option("scenario", validate_path, "scenario file")->required();
  validate_cmd->add_option("--set", validate_sets, "override a value: key.path=value (repeatable)");

  triflock::io::BenchOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "measure simulation speed on a synthetic swarm");
  bench_cmd->add_option("--uavs", bench.uavs, "UAVs")->check(CLI::PositiveNumber);
  bench_cmd->add_option("--obstacles", bench.obstacles, "pillars")->check(CLI::NonNegativeNumber);
  bench_cmd->add_option("--steps", bench.steps, "steps to time")->check(CLI::PositiveNumber);
  bench_cmd->add_option("--warmup", bench.warmup, "steps flown before the timed ones (default 1)")
      ->check(CLI::NonNegativeNumber);
  bench_cmd->add_option("--threads", bench.threads, "worker threads (0 = all cores)")->check(CLI::NonNegativeNumber);
  bench_cmd->add_option("--seed", bench.seed, "seed of the synthetic world");
  bench_cmd->add_option("--memory-kib", bench.memory_kib, "planner.memory_kib of every UAV (default 8; 0: memoryless)")
      ->check(CLI::Range(0, 1024));
  bench_cmd->add_option("--pillar-size", bench.pillar_size_m, "pillar side in m (default: 5% of the swarm's square)")
      ->check(CLI::NonNegativeNumber);
  bench_cmd
      ->add_option("--swarm-metrics", bench.swarm_metrics,
                   "on | off | compare: fly with the swarm metrics, without, or both interleaved (default on)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, triflock::io::SwarmMetricsMode>{
          {"on", triflock::io::SwarmMetricsMode::kOn},
          {"off", triflock::io::SwarmMetricsMode::kOff},
          {"compare", triflock::io::SwarmMetricsMode::kCompare}}));
  bench_cmd->add_option("--rounds", bench.rounds, "compare: interleaved rounds the steps are split into (default 5)")
      ->check(CLI::PositiveNumber);

  std::string plot_dir;
  auto* plot_cmd = app.add_subcommand("plot", "draw PNG and SVG figures of a run folder with gnuplot");
  plot_cmd->add_option("run_dir", plot_dir, "a run folder written by triflock run")->required();

  // docs/worlds.md
  triflock::scenario::WorldsOptions worlds;
  std::vector<std::string> worlds_kinds;
  std::string worlds_dir;
  auto* worlds_cmd = app.add_subcommand("worlds", "write random, reachable scenarios and their worlds.csv");
  worlds_cmd->add_option("--count", worlds.count, "how many worlds")->required()->check(CLI::NonNegativeNumber);
  worlds_cmd->add_option("--seed", worlds.seed, "batch seed (same arguments, same bytes)")->required();
  worlds_cmd->add_option("--uavs", worlds.uavs, "swarm sizes to draw from (default 3,5,15,100,1000)")
      ->delimiter(',')
      ->check(CLI::Range(1, 100000));
  worlds_cmd->add_option("--kinds", worlds_kinds, "kinds to draw from (default all)")->delimiter(',');
  worlds_cmd->add_option("-o,--out", worlds_dir, "output folder")->required();

  triflock::io::SweepOptions sweep;
  std::string sweep_seeds, sweep_keep = "failed", sweep_dir;
  auto* sweep_cmd = app.add_subcommand("sweep", "fly scenarios x seeds; write sweep.csv and summary.json");
  sweep_cmd->add_option("paths", sweep.paths, "scenario files or folders of *.yaml")->required();
  sweep_cmd->add_option("--seeds", sweep_seeds, "seeds A..B (default: each scenario's own)");
  sweep_cmd->add_option("--set", sweep.sets, "override a value in every run: key.path=value (repeatable)");
  sweep_cmd->add_option("-j,--jobs", sweep.jobs, "runs at once (0 = all cores)")->check(CLI::NonNegativeNumber);
  sweep_cmd->add_option("--keep", sweep_keep, "run folders kept: none, failed (default) or all")
      ->check(CLI::IsMember({"none", "failed", "all"}));
  sweep_cmd->add_option("-o,--out", sweep_dir, "output folder")->required();

  // docs/compare.md
  triflock::io::CompareOptions compare;
  std::string compare_algorithms, compare_seeds, compare_dir;
  auto* compare_cmd = app.add_subcommand(
      "compare", "fly scenarios x algorithms x seeds; write compare.csv, compare.md and compare.html");
  compare_cmd->add_option("paths", compare.paths, "scenario files or folders of *.yaml")->required();
  compare_cmd->add_option("--algorithms", compare_algorithms, "algorithms a,b,...: epbha, reynolds, olfati-saber, vasarhelyi")
      ->required();
  compare_cmd->add_option("--seeds", compare_seeds, "seeds A..B (default: each scenario's own)");
  compare_cmd->add_option("--set", compare.sets, "override a value in every run: key.path=value (repeatable)");
  compare_cmd->add_option("-j,--jobs", compare.jobs, "runs at once (0 = all cores)")->check(CLI::NonNegativeNumber);
  compare_cmd->add_option("-o,--out", compare_dir, "output folder")->required();

  std::string replay_path;
  auto* replay_cmd = app.add_subcommand("replay", "replay a trace from run --trace: exit 0 if every tick is the same");
  replay_cmd->add_option("trace", replay_path, "trace file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*run_cmd) return Run(run);
    if (*replay_cmd) return Replay(replay_path);
    if (*validate_cmd) {
      triflock::scenario::LoadOptions options;
      options.overrides = validate_sets;
      const auto def = triflock::scenario::LoadScenarioFile(validate_path, options);
      (void)triflock::sim::BuildWorld(def);
      std::printf("%s: valid (%d UAVs, %zu obstacle boxes)\n", validate_path.c_str(), def.swarm.count,
                  def.obstacles.size());
      return kExitAccomplished;
    }
    if (*worlds_cmd) {
      if (!worlds_kinds.empty()) {
        worlds.kinds.clear();
        for (const auto& k : worlds_kinds) worlds.kinds.push_back(triflock::scenario::ParseWorldKind(k));
      }
      const bool tty = isatty(STDERR_FILENO) != 0;
      triflock::scenario::WriteWorlds(worlds, worlds_dir, [&](const auto& w, int i) {
        if (tty) std::fprintf(stderr, "\r%d / %d worlds: %s   ", i + 1, worlds.count, w.name.c_str());
      });
      if (tty) std::fprintf(stderr, "\n");
      std::printf("%s: %d worlds and worlds.csv\n", worlds_dir.c_str(), worlds.count);
      return kExitAccomplished;
    }
    if (*sweep_cmd) {
      if (!sweep_seeds.empty()) sweep.seeds = triflock::io::ParseSeedRange(sweep_seeds);
      sweep.keep = triflock::io::ParseSweepKeep(sweep_keep);
      sweep.out = sweep_dir;
      sweep.binary = fs::read_symlink("/proc/self/exe");
      sweep.progress = isatty(STDERR_FILENO) != 0;
#ifdef TRIFLOCK_HAVE_MPI
      // only a sweep under mpirun initialises MPI (docs/cluster.md)
      if (triflock::mpi::LaunchedAsRanks()) return triflock::mpi::RunSweep(sweep);
#endif
      return triflock::io::RunSweep(sweep);
    }
    if (*compare_cmd) {
#ifdef TRIFLOCK_HAVE_MPI
      // every rank would fly the whole comparison into the same folder (docs/compare.md)
      if (triflock::mpi::LaunchedAsRanks()) throw std::invalid_argument("compare: not under mpirun (run it on one node)");
#endif
      compare.algorithms = triflock::io::ParseAlgorithms(compare_algorithms);
      if (!compare_seeds.empty()) compare.seeds = triflock::io::ParseSeedRange(compare_seeds);
      compare.out = compare_dir;
      compare.binary = fs::read_symlink("/proc/self/exe");
      compare.progress = isatty(STDERR_FILENO) != 0;
      const int code = triflock::io::RunCompare(compare);
      std::printf("%s: compare.csv, compare.md, compare.html\n", compare_dir.c_str());
      return code;
    }
    if (*bench_cmd) return triflock::io::RunBench(bench, std::cout);
    if (*plot_cmd) {
      for (const auto& file : triflock::io::PlotRun(plot_dir)) std::printf("%s\n", file.string().c_str());
      return kExitAccomplished;
    }
  } catch (const triflock::scenario::ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const triflock::io::OutputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitCannotWrite;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  return kExitBadInput;
}
