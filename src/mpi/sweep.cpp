// `mpirun -np K triflock sweep ...` (docs/cluster.md, "How it works").
//
// Rank 0 is the coordinator: it plans the runs (io::PlanSweep, so bad input is found before
// anything flies), sends the plan to every rank, then answers each request for work with
// the next run index, keeps the rows it is sent and writes the files. Every rank, rank 0
// included, flies up to J runs at once, each through io::FlySweepRun: a child process, as
// in a local sweep, so a crashing flight is one failed row. Only the main thread of a rank
// calls MPI (MPI_THREAD_FUNNELED); it polls with MPI_Iprobe and a short sleep rather than
// a blocking receive, which Open MPI spins a core on.
#include "triflock/mpi/sweep.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <list>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "triflock/io/output_error.hpp"

namespace triflock::mpi {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

// message tags
constexpr int kTagRequest = 1;  // worker -> 0: give me a run (no payload)
constexpr int kTagAssign = 2;   // 0 -> worker: int64 run index, -1 when there is none left
constexpr int kTagRow = 3;      // worker -> 0: {"index": k, "row": {...}} as JSON text
constexpr int kTagBye = 4;      // worker -> 0: nothing running, nothing asked
constexpr int kTagExit = 5;     // 0 -> worker: two ints, the sweep's exit status and whether to finalise
constexpr int kTagAlive = 6;    // worker -> 0: still flying (no payload)

// The exit column of a run lost with its rank (docs/cluster.md, "When a rank dies").
constexpr int kExitLost = -2;
// A worker that has not been heard from for this long is taken as dead (the environment's
// TRIFLOCK_MPI_LOST_AFTER, in seconds, changes it); a rank with runs flying sends a heartbeat
// every kAlivePeriod, so a long flight is not mistaken for a lost one.
constexpr auto kAlivePeriod = std::chrono::seconds(1);
constexpr double kLostAfterDefault_s = 30;
constexpr double kLostAfterMin_s = 3;
constexpr auto kPoll = std::chrono::milliseconds(2);

std::atomic<int> g_mpi_signal{0};
extern "C" void OnMpiSweepSignal(int sig) { g_mpi_signal.store(sig); }

// MPI's init and finalise, and the world's size and rank.
class Session {
 public:
  Session() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    // errors come back as codes: a lost peer must not abort the coordinator
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  }
  ~Session() {
    if (!skip_finalize_) MPI_Finalize();
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int size() const { return size_; }
  int rank() const { return rank_; }
  // MPI_Finalize waits for every rank; with one gone it would wait forever
  void SkipFinalize() { skip_finalize_ = true; }

 private:
  int size_ = 1, rank_ = 0;
  bool skip_finalize_ = false;
};

template <typename T>
json Opt(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}
template <typename T>
std::optional<T> Opt(const json& j) {
  return j.is_null() ? std::nullopt : std::optional<T>(j.get<T>());
}

// A row as JSON: doubles print with the shortest text that reads back to the same bits.
json RowToJson(const io::SweepRow& r) {
  return {{"scenario", r.scenario},
          {"seed", r.seed},
          {"uavs_declared", r.uavs_declared},
          {"exit", r.exit},
          {"success", r.success},
          {"uav_count", Opt(r.uav_count)},
          {"goals_reached", Opt(r.goals_reached)},
          {"uav_obstacle", Opt(r.uav_obstacle)},
          {"uav_uav", Opt(r.uav_uav)},
          {"messages_sent", Opt(r.messages_sent)},
          {"time_to_goal_s", Opt(r.time_to_goal_s)},
          {"completion_time_s", Opt(r.completion_time_s)},
          {"leader_path_m", Opt(r.leader_path_m)},
          {"optimum_m", Opt(r.optimum_m)},
          {"wall_time_s", r.wall_time_s}};
}

io::SweepRow RowFromJson(const json& j) {
  io::SweepRow r;
  r.scenario = j.at("scenario").get<std::string>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.uavs_declared = j.at("uavs_declared").get<int>();
  r.exit = j.at("exit").get<int>();
  r.success = j.at("success").get<bool>();
  r.uav_count = Opt<int>(j.at("uav_count"));
  r.goals_reached = Opt<int>(j.at("goals_reached"));
  r.uav_obstacle = Opt<std::int64_t>(j.at("uav_obstacle"));
  r.uav_uav = Opt<std::int64_t>(j.at("uav_uav"));
  r.messages_sent = Opt<std::int64_t>(j.at("messages_sent"));
  r.time_to_goal_s = Opt<double>(j.at("time_to_goal_s"));
  r.completion_time_s = Opt<double>(j.at("completion_time_s"));
  r.leader_path_m = Opt<double>(j.at("leader_path_m"));
  r.optimum_m = Opt<double>(j.at("optimum_m"));
  r.wall_time_s = j.at("wall_time_s").get<double>();
  return r;
}

json PlanToJson(const std::vector<io::SweepRun>& plan) {
  json runs = json::array();
  for (const io::SweepRun& p : plan) {
    runs.push_back({{"file", p.file.string()},
                    {"scenario", p.scenario},
                    {"seed", Opt(p.seed)},
                    {"row_seed", p.row_seed},
                    {"uavs", p.uavs},
                    {"optimum_m", Opt(p.optimum_m)}});
  }
  return runs;
}

std::vector<io::SweepRun> PlanFromJson(const json& runs) {
  std::vector<io::SweepRun> plan;
  for (const json& j : runs) {
    io::SweepRun p;
    p.file = j.at("file").get<std::string>();
    p.scenario = j.at("scenario").get<std::string>();
    p.seed = Opt<std::uint64_t>(j.at("seed"));
    p.row_seed = j.at("row_seed").get<std::uint64_t>();
    p.uavs = j.at("uavs").get<int>();
    p.optimum_m = Opt<double>(j.at("optimum_m"));
    plan.push_back(std::move(p));
  }
  return plan;
}

// The plan, or rank 0's exit status when planning failed, to every rank.
// The first int is the status (0: a plan follows), the second the plan's length.
void BroadcastText(std::string& text, int& status) {
  long long head[2] = {status, static_cast<long long>(text.size())};
  MPI_Bcast(head, 2, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  status = static_cast<int>(head[0]);
  text.resize(static_cast<std::size_t>(head[1]));
  if (head[1] > 0) MPI_Bcast(text.data(), static_cast<int>(head[1]), MPI_CHAR, 0, MPI_COMM_WORLD);
}

// The runs this rank flies at once, each on its own thread; finished rows wait for the
// main thread (the only one that calls MPI) to take them.
class Flights {
 public:
  Flights(const io::SweepOptions& options, const std::vector<io::SweepRun>& plan) : options_(options), plan_(plan) {}
  ~Flights() {
    for (Slot& s : slots_) s.thread.join();
  }
  Flights(const Flights&) = delete;
  Flights& operator=(const Flights&) = delete;

  void Start(std::size_t k) {
    Slot& slot = slots_.emplace_back();
    slot.thread = std::thread([this, k, done = &slot.done] {
      io::SweepRow row = io::FlySweepRun(options_, plan_[k]);
      std::lock_guard lock(mutex_);
      finished_.emplace_back(k, std::move(row));
      done->store(true);
    });
  }
  std::size_t running() const { return slots_.size(); }
  // the rows finished since the last call
  std::vector<std::pair<std::size_t, io::SweepRow>> Take() {
    for (auto it = slots_.begin(); it != slots_.end();) {
      if (it->done.load()) {
        it->thread.join();
        it = slots_.erase(it);
      } else {
        ++it;
      }
    }
    std::lock_guard lock(mutex_);
    return std::exchange(finished_, {});
  }

 private:
  struct Slot {
    std::atomic<bool> done{false};
    std::thread thread;
  };
  const io::SweepOptions& options_;
  const std::vector<io::SweepRun>& plan_;
  std::list<Slot> slots_;  // a list: a running thread holds its slot's address
  std::mutex mutex_;
  std::vector<std::pair<std::size_t, io::SweepRow>> finished_;
};

int Slots(const io::SweepOptions& options) { return options.jobs > 0 ? options.jobs : 1; }

// A message's payload as text (an empty one for tags without).
std::optional<std::string> Receive(int source, int tag) {
  MPI_Status status;
  if (MPI_Probe(source, tag, MPI_COMM_WORLD, &status) != MPI_SUCCESS) return std::nullopt;
  int n = 0;
  MPI_Get_count(&status, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  if (MPI_Recv(text.data(), n, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE) != MPI_SUCCESS) {
    return std::nullopt;
  }
  return text;
}

int Send(const std::string& text, int dest, int tag) {
  return MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

// A rank's exit status, and whether MPI_Finalize may be called: it waits for every rank, and
// with one gone (or rank 0 gone after an interrupt) it would wait forever.
struct Outcome {
  int code = 1;
  bool finalize = false;
};

// Rank 0: hand out runs, fly its own share, gather the rows.
Outcome Coordinate(Session& session, const io::SweepOptions& options, const std::vector<io::SweepRun>& plan,
                   Clock::duration lost_after) {
  const std::size_t n = plan.size();
  std::vector<std::optional<io::SweepRow>> rows(n);
  std::vector<int> owner(n, -1);  // the worker rank flying each run (-1: not handed out or rank 0's own)
  struct Worker {
    bool bye = false, lost = false;
    Clock::time_point heard = Clock::now();
  };
  std::vector<Worker> workers(static_cast<std::size_t>(session.size()));
  workers[0].bye = true;  // rank 0 itself
  std::size_t next = 0;
  Flights own(options, plan);
  const std::size_t own_slots = static_cast<std::size_t>(Slots(options));

  auto stopped = [&] { return g_mpi_signal.load() != 0; };
  auto lose = [&](int r) {
    Worker& w = workers[static_cast<std::size_t>(r)];
    if (w.lost || w.bye) return;
    w.lost = true;
    std::fprintf(stderr, "sweep: rank %d stopped answering; its runs are lost\n", r);
    for (std::size_t k = 0; k < n; ++k) {
      if (owner[k] == r && !rows[k]) {
        io::SweepRow row;
        row.scenario = plan[k].scenario;
        row.seed = plan[k].row_seed;
        row.uavs_declared = plan[k].uavs;
        row.optimum_m = plan[k].optimum_m;
        row.exit = kExitLost;
        rows[k] = std::move(row);
      }
    }
  };
  auto all_done = [&] {
    if (stopped()) return true;  // interrupted: the finished rows are written at once
    for (const Worker& w : workers) {
      if (!w.bye && !w.lost) return false;
    }
    if (own.running() > 0) return false;
    for (const auto& r : rows) {
      if (!r) return false;
    }
    return true;
  };

  while (!all_done()) {
    bool idle = true;
    // rank 0's own flights
    for (auto& [k, row] : own.Take()) rows[k] = std::move(row);
    while (!stopped() && own.running() < own_slots && next < n) own.Start(next++);
    // messages
    for (;;) {
      int flag = 0;
      MPI_Status status;
      if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS || !flag) break;
      idle = false;
      const int r = status.MPI_SOURCE;
      const auto text = Receive(r, status.MPI_TAG);
      if (!text) {
        lose(r);
        continue;
      }
      Worker& w = workers[static_cast<std::size_t>(r)];
      w.heard = Clock::now();
      if (w.lost) {
        // heard again after being given up (stopped, not dead): its runs stay lost; no more
        // work for it, and leave at once
        if (status.MPI_TAG == kTagRequest) {
          const std::int64_t none = -1;
          MPI_Send(&none, 1, MPI_INT64_T, r, kTagAssign, MPI_COMM_WORLD);
        } else if (status.MPI_TAG == kTagBye) {
          const int message[2] = {0, 0};
          MPI_Send(message, 2, MPI_INT, r, kTagExit, MPI_COMM_WORLD);
        }
        continue;
      }
      if (status.MPI_TAG == kTagRequest) {
        std::int64_t k = -1;
        if (!stopped() && next < n) {
          k = static_cast<std::int64_t>(next++);
          owner[static_cast<std::size_t>(k)] = r;
        }
        if (MPI_Send(&k, 1, MPI_INT64_T, r, kTagAssign, MPI_COMM_WORLD) != MPI_SUCCESS) lose(r);
      } else if (status.MPI_TAG == kTagRow) {
        try {
          const json j = json::parse(*text);
          const auto k = j.at("index").get<std::size_t>();
          if (k < n && owner[k] == r) rows[k] = RowFromJson(j.at("row"));
        } catch (const std::exception& e) {
          std::fprintf(stderr, "sweep: rank %d sent a bad row: %s\n", r, e.what());
        }
      } else if (status.MPI_TAG == kTagBye) {
        w.bye = true;
      }
    }
    // a worker silent for too long (no heartbeat, no request) is taken as dead
    const auto now = Clock::now();
    for (int r = 1; r < session.size(); ++r) {
      const Worker& w = workers[static_cast<std::size_t>(r)];
      if (!w.bye && !w.lost && now - w.heard > lost_after) lose(r);
    }
    if (idle) std::this_thread::sleep_for(kPoll);
  }

  for (auto& [k, row] : own.Take()) rows[k] = std::move(row);
  Outcome outcome;
  outcome.finalize = !stopped();
  for (const Worker& w : workers) outcome.finalize = outcome.finalize && !w.lost;
  std::vector<io::SweepRow> done;
  for (auto& r : rows) {
    if (r) done.push_back(std::move(*r));
  }
  auto tell = [&](int code) {
    const int message[2] = {code, outcome.finalize ? 1 : 0};
    for (int r = 1; r < session.size(); ++r) {
      if (!workers[static_cast<std::size_t>(r)].lost) MPI_Send(message, 2, MPI_INT, r, kTagExit, MPI_COMM_WORLD);
    }
  };
  try {
    outcome.code = io::FinishSweep(options, done, stopped());
  } catch (const io::OutputError&) {
    tell(3);
    if (!outcome.finalize) session.SkipFinalize();
    throw;
  }
  tell(outcome.code);
  return outcome;
}

// A worker rank: ask for runs, fly them, send the rows. MPI errors give up on rank 0.
Outcome Work(const io::SweepOptions& options, const std::vector<io::SweepRun>& plan) {
  Flights flights(options, plan);
  const std::size_t slots = static_cast<std::size_t>(Slots(options));
  std::size_t asked = 0;
  bool none_left = false;
  auto last_sent = Clock::now();
  bool told = false;  // rank 0 sent the exit status early
  while (!(none_left && asked == 0 && flights.running() == 0)) {
    bool idle = true;
    for (auto& [k, row] : flights.Take()) {
      const std::string text = json{{"index", k}, {"row", RowToJson(row)}}.dump();
      if (Send(text, 0, kTagRow) != MPI_SUCCESS) return {};
      last_sent = Clock::now();
      idle = false;
    }
    while (!none_left && g_mpi_signal.load() == 0 && flights.running() + asked < slots) {
      if (MPI_Send(nullptr, 0, MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD) != MPI_SUCCESS) return {};
      last_sent = Clock::now();
      ++asked;
    }
    if (g_mpi_signal.load() != 0) none_left = true;  // finish what flies, ask for nothing more
    int flag = 0;
    // rank 0 is done without this rank (interrupted, or it took this rank for lost)
    if (MPI_Iprobe(0, kTagExit, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE) != MPI_SUCCESS) return {};
    if (flag) {
      told = true;
      break;
    }
    if (asked > 0 && MPI_Iprobe(0, kTagAssign, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE) == MPI_SUCCESS && flag) {
      std::int64_t k = -1;
      if (MPI_Recv(&k, 1, MPI_INT64_T, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE) != MPI_SUCCESS) return {};
      --asked;
      idle = false;
      if (k < 0 || static_cast<std::size_t>(k) >= plan.size()) {
        none_left = true;
      } else {
        flights.Start(static_cast<std::size_t>(k));
      }
    }
    if (flights.running() > 0 && Clock::now() - last_sent > kAlivePeriod) {
      if (MPI_Send(nullptr, 0, MPI_CHAR, 0, kTagAlive, MPI_COMM_WORLD) != MPI_SUCCESS) return {};
      last_sent = Clock::now();
    }
    if (idle) std::this_thread::sleep_for(kPoll);
  }
  if (!told && MPI_Send(nullptr, 0, MPI_CHAR, 0, kTagBye, MPI_COMM_WORLD) != MPI_SUCCESS) return {};
  // the status, once rank 0 has written the files; polled, not a spinning blocking receive
  while (!told) {
    int flag = 0;
    if (MPI_Iprobe(0, kTagExit, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE) != MPI_SUCCESS) return {};
    told = flag != 0;
    if (!told) std::this_thread::sleep_for(kPoll);
  }
  int message[2] = {1, 0};
  if (MPI_Recv(message, 2, MPI_INT, 0, kTagExit, MPI_COMM_WORLD, MPI_STATUS_IGNORE) != MPI_SUCCESS) return {};
  // rank 0 returns the status: mpirun ends the job as soon as one rank exits non-zero
  return {0, message[1] != 0};
}

// SIGINT and SIGTERM set the flag while the sweep runs.
class SignalScope {
 public:
  SignalScope() {
    g_mpi_signal.store(0);
    old_int_ = std::signal(SIGINT, OnMpiSweepSignal);
    old_term_ = std::signal(SIGTERM, OnMpiSweepSignal);
  }
  ~SignalScope() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  void (*old_int_)(int) = SIG_DFL;
  void (*old_term_)(int) = SIG_DFL;
};

}  // namespace

bool LaunchedAsRanks() {
  // Open MPI's mpirun, then MPICH's and Slurm's PMI; PMIx (srun --mpi=pmix) names no size
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v) > 1;
  }
  return std::getenv("PMIX_RANK") != nullptr;
}

int RunSweep(const io::SweepOptions& options) {
  double lost_after_s = kLostAfterDefault_s;
  if (const char* v = std::getenv("TRIFLOCK_MPI_LOST_AFTER")) {
    char* end = nullptr;
    lost_after_s = std::strtod(v, &end);
    if (end == v || *end != '\0' || !(lost_after_s >= kLostAfterMin_s)) {
      throw std::invalid_argument(
          fmt::format("TRIFLOCK_MPI_LOST_AFTER: '{}' is not a number of seconds of at least {}", v, kLostAfterMin_s));
    }
  }
  Session session;
  if (session.size() == 1) return io::RunSweep(options);

  std::string text;
  int status = 0;
  std::vector<io::SweepRun> plan;
  if (session.rank() == 0) {
    try {
      plan = io::PlanSweep(options);
      io::PrepareSweepOutput(options);
      text = PlanToJson(plan).dump();
    } catch (const io::OutputError&) {
      status = 3;
      BroadcastText(text, status);
      throw;
    } catch (...) {
      status = 2;
      BroadcastText(text, status);
      throw;
    }
  }
  BroadcastText(text, status);
  if (status != 0) return 0;  // rank 0 reports it and returns the status
  if (session.rank() != 0) plan = PlanFromJson(json::parse(text));

  SignalScope signals;
  const auto lost_after = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(lost_after_s));
  const Outcome outcome =
      session.rank() == 0 ? Coordinate(session, options, plan, lost_after) : Work(options, plan);
  if (!outcome.finalize) session.SkipFinalize();
  return outcome.code;
}

}  // namespace triflock::mpi
