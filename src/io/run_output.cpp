#include "triflock/io/run_output.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

#include "number_format.hpp"
#include "triflock/io/report.hpp"
#include "triflock/io/trajectory_file.hpp"

namespace triflock::io {

namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kFrameBudgetUavFrames = 1'000'000;  // report size bound (docs/report-data.md)
constexpr std::int64_t kMaxFrames = 20'000;
constexpr std::size_t kMaxReportEvents = 5000;
constexpr std::uint32_t kReportMemoryCells = 100'000;  // remembered cells drawn, over all UAVs
constexpr std::size_t kFlushBytes = 1 << 20;

std::string Base64(const void* data, std::size_t size) {
  static constexpr char kTable[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* in = static_cast<const std::uint8_t*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const std::uint32_t v = (std::uint32_t{in[i]} << 16) | (std::uint32_t{in[i + 1]} << 8) | in[i + 2];
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += kTable[(v >> 6) & 63];
    out += kTable[v & 63];
  }
  if (i < size) {
    std::uint32_t v = std::uint32_t{in[i]} << 16;
    if (i + 1 < size) v |= std::uint32_t{in[i + 1]} << 8;
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += i + 1 < size ? kTable[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

nlohmann::ordered_json OptionalNumber(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json EventJson(const sim::Event& e, double dt) {
  nlohmann::ordered_json j;
  j["t"] = std::round(e.Time(dt) * 1e6) / 1e6;
  j["type"] = sim::EventTypeName(e.type);
  j["uav"] = e.uav;
  if (e.type == sim::Event::Type::kCollisionUav) j["other"] = e.other;
  if (e.type == sim::Event::Type::kRepair) j["leader"] = e.other;  // -1: promoted to lead the team
  j["mode"] = core::ModeName(e.mode);
  return j;
}

// the swarm metrics' values in the order of kSwarmMetricNames (docs/metrics.md)
constexpr std::size_t kSwarmValues = kSwarmMetricNames.size();
std::array<double, kSwarmValues> SwarmValues(const sim::SwarmFigures& f) {
  return {f.safety,  f.order,    f.union_share, f.connectivity, f.obstacle_safety, f.phi_vel,
          f.phi_corr, f.phi_coll, f.phi_wall,   f.phi_disc,     f.phi_cluster,     f.fitness};
}

}  // namespace

void PrepareRunFolder(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw OutputError(dir, error, "cannot create the folder");
  for (const std::string_view name : kRunFiles) {
    const fs::path path = dir / name;
    if (!fs::remove(path, error) && error) throw OutputError(path, error, "cannot remove the earlier run's file");
  }
}

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {
  partial_ = path_;
  partial_ += ".partial";
  file_ = std::fopen(partial_.c_str(), "wb");
  if (!file_) throw OutputError::FromErrno(partial_);
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    fs::remove(partial_, ec);
  }
}

void AtomicFile::Write(std::string_view bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) throw OutputError::FromErrno(partial_);
}

void AtomicFile::Close() {
  if (!file_) return;
  errno = 0;
  const bool flushed = std::fflush(file_) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed) errno = flush_errno;
  if (!flushed || !closed) throw OutputError::FromErrno(partial_);
}

void AtomicFile::Commit() {
  if (committed_) return;
  Close();
  std::error_code error;
  fs::rename(partial_, path_, error);
  if (error) throw OutputError(path_, error, "cannot rename into place");
  committed_ = true;
}

void WriteFileAtomic(const fs::path& path, std::string_view bytes) {
  AtomicFile f(path);
  f.Write(bytes);
  f.Commit();
}

char* TextBuffer::Reserve(std::size_t bytes) {
  if (size_ + bytes > capacity_) {
    const std::size_t capacity = std::max({size_ + bytes, 2 * capacity_, std::size_t{1} << 16});
    std::unique_ptr<char[]> data(new char[capacity]);
    if (size_ > 0) std::memcpy(data.get(), data_.get(), size_);
    data_ = std::move(data);
    capacity_ = capacity;
  }
  return data_.get() + size_;
}

void TextBuffer::Append(std::string_view text) {
  char* out = Reserve(text.size());
  if (!text.empty()) std::memcpy(out, text.data(), text.size());
  Commit(out + text.size());
}

nlohmann::ordered_json MetricsJson(const sim::Metrics& m, double wall_time_s, bool interrupted) {
  nlohmann::ordered_json j;
  j["success"] = m.success;
  j["interrupted"] = interrupted;
  j["uav_count"] = m.uav_count;
  j["steps"] = m.steps;
  j["sim_time_s"] = m.sim_time_s;
  j["time_to_goal_s"] = OptionalNumber(m.time_to_goal_s);
  j["completion_time_s"] = OptionalNumber(m.completion_time_s);
  j["goals_reached"] = m.goals_reached;
  // planning with memory: the UAVs whose goal was proved unreachable (docs/algorithm.md §12)
  if (m.planning_memory) j["unreachable"] = m.unreachable;
  j["collisions"] = {{"uav_obstacle", m.collisions_uav_obstacle}, {"uav_uav", m.collisions_uav_uav}};
  j["min_separation_m"] = OptionalNumber(m.min_separation_m);
  j["min_clearance_m"] = m.min_clearance_m;
  j["path_length_m"] = {{"mean", m.path_length_mean_m}, {"max", m.path_length_max_m}};
  j["formation_error_m"] = {{"rms", m.formation_error_rms_m}, {"max", m.formation_error_max_m}};
  j["messages"] = {{"sent", m.messages_sent}, {"delivered", m.messages_delivered}, {"bytes", m.message_bytes}};
  j["follower_wait_s"] = {{"mean", m.follower_wait_mean_s}, {"max", m.follower_wait_max_s}};
  j["passage"] = {{"uavs", m.passage_uavs}, {"flow_uavs_per_s", OptionalNumber(m.passage_flow_uavs_per_s)}};
  j["faults"] = {{"uav_failures", m.uav_failures},
                 {"repairs", m.repairs},
                 {"readings_dropped", m.readings_dropped},
                 {"nan_readings", m.nan_readings}};
  if (m.swarm) {
    nlohmann::ordered_json swarm;
    const auto values = SwarmValues(*m.swarm);
    for (std::size_t k = 0; k < kSwarmValues; ++k) swarm[std::string(kSwarmMetricNames[k])] = values[k];
    j["swarm"] = std::move(swarm);
  }
  j["wall_time_s"] = wall_time_s;
  return j;
}

RunRecorder::RunRecorder(fs::path dir, std::string resolved_yaml, const sim::OutputDef& output)
    : dir_(std::move(dir)),
      resolved_yaml_(std::move(resolved_yaml)),
      output_(output),
      timeseries_(dir_ / "timeseries.csv") {
  if (output_.every < 1) throw std::invalid_argument("output.every must be at least 1");
  if (output_.trajectory == sim::TrajectoryFormat::kCsv) {
    trajectory_.emplace(dir_ / kTrajectoryCsv);
    trajectory_buffer_.Append("t,id,x,y,z,mode,leader\n");
  }
  if (output_.events) events_.emplace(dir_ / "events.jsonl");
  std::string header = "t,min_separation_m,formation_error_rms_m,formation_error_max_m,messages_sent";
  for (const std::string_view name : kSwarmMetricNames) {
    header += ',';
    header += name;
  }
  timeseries_buffer_.Append(header + "\n");
}

RunRecorder::~RunRecorder() = default;

void RunRecorder::FlushBuffers(bool force) {
  if (trajectory_ && (force || trajectory_buffer_.size() > kFlushBytes)) {
    trajectory_->Write(trajectory_buffer_.view());
    trajectory_buffer_.clear();
  }
  if (events_ && (force || events_buffer_.size() > kFlushBytes)) {
    events_->Write(events_buffer_);
    events_buffer_.clear();
  }
  if (force || timeseries_buffer_.size() > kFlushBytes) {
    timeseries_.Write(timeseries_buffer_.view());
    timeseries_buffer_.clear();
  }
}

void RunRecorder::KeepFrame(const sim::Simulation& sim) {
  const auto n = static_cast<std::size_t>(sim.world().count);
  const sim::StepSummary& s = sim.last_summary();
  frame_t_.push_back(sim.time());
  // one frame: n positions, modes, sensor bits and links, appended in place
  const std::size_t at = frame_mode_.size();
  if (frame_mode_.capacity() < at + n) {
    // room for the whole budget at once (then the frame arrays never move again)
    const std::size_t budget = static_cast<std::size_t>(kFrameBudgetUavFrames) + n;
    frame_pos_.reserve(3 * budget);
    frame_mode_.reserve(budget);
    frame_sensors_.reserve(budget);
    frame_linked_.reserve(budget);
  }
  frame_pos_.resize(3 * (at + n));
  frame_mode_.resize(at + n);
  frame_sensors_.resize(at + n);
  frame_linked_.resize(at + n);
  float* pos = frame_pos_.data() + 3 * at;
  const double* xs = sim.x().data();
  const double* ys = sim.y().data();
  const double* zs = sim.z().data();
  for (std::size_t i = 0; i < n; ++i) {
    pos[3 * i] = static_cast<float>(xs[i]);
    pos[3 * i + 1] = static_cast<float>(ys[i]);
    pos[3 * i + 2] = static_cast<float>(zs[i]);
  }
  static_assert(sizeof(core::Mode) == 1);
  std::memcpy(frame_mode_.data() + at, sim.modes().data(), n);
  std::memcpy(frame_sensors_.data() + at, sim.sensor_bits().data(), n);
  std::memcpy(frame_linked_.data() + at, sim.following().data(), n);
  frame_min_sep_.push_back(s.min_separation_m ? nlohmann::ordered_json(*s.min_separation_m)
                                              : nlohmann::ordered_json(nullptr));
  frame_formation_.push_back(s.formation_error_rms_m);
  const double span = sim.time() - last_frame_t_;
  frame_messages_per_s_.push_back(span > 0.0 ? static_cast<double>(messages_since_frame_) / span : 0.0);
  messages_since_frame_ = 0;
  last_frame_t_ = sim.time();

  // over budget: drop every other frame and keep half as many from now on
  const auto frames = static_cast<std::int64_t>(frame_t_.size());
  if (frames * static_cast<std::int64_t>(n) > kFrameBudgetUavFrames || frames > kMaxFrames) {
    auto halve = [](auto& v, std::size_t width) {
      std::size_t out = 0;
      for (std::size_t f = 0; f * width < v.size(); f += 2) {
        for (std::size_t k = 0; k < width; ++k) v[out * width + k] = v[f * width + k];
        ++out;
      }
      v.resize(out * width);
    };
    halve(frame_t_, 1);
    halve(frame_pos_, 3 * n);
    halve(frame_mode_, n);
    halve(frame_sensors_, n);
    halve(frame_linked_, n);
    halve(frame_min_sep_, 1);
    halve(frame_formation_, 1);
    halve(frame_messages_per_s_, 1);
    stride_ *= 2;
  }
}

void RunRecorder::Record(const sim::Simulation& sim) {
  const sim::StepSummary& s = sim.last_summary();
  messages_since_row_ += s.messages_sent;
  // the initial state (the first call) and every `every`-th step after it
  if (steps_seen_++ % output_.every == 0) {
    if (output_.trajectory == sim::TrajectoryFormat::kCsv) RecordCsvRows(sim);
    if (output_.trajectory == sim::TrajectoryFormat::kHdf5) RecordH5Rows(sim);
    RecordTimeseriesRow(sim);
    messages_since_row_ = 0;
  }
  for (const sim::Event& e : sim.events()) {
    const auto j = EventJson(e, sim.world().def.sim.dt);
    if (events_) {
      events_buffer_ += j.dump();
      events_buffer_ += '\n';
    }
    if (report_events_.size() < kMaxReportEvents) report_events_.push_back(j);
  }
  messages_since_frame_ += s.messages_sent;
  if (frames_seen_++ % stride_ == 0) KeepFrame(sim);
  FlushBuffers(false);
}

void RunRecorder::RecordH5Rows(const sim::Simulation& sim) {
  const auto n = static_cast<std::size_t>(sim.world().count);
  if (!trajectory_h5_) {
    trajectory_h5_ = std::make_unique<Hdf5TrajectoryWriter>(dir_ / kTrajectoryH5, sim.world().count,
                                                            sim.world().def.sim.dt, output_.every);
  }
  leader_scratch_.resize(n);
  const std::int32_t* leaders = sim.leaders().data();
  const std::uint8_t* following = sim.following().data();
  for (std::size_t i = 0; i < n; ++i) leader_scratch_[i] = following[i] ? leaders[i] : -1;
  trajectory_h5_->Append(sim.time(), n, sim.x().data(), sim.y().data(), sim.z().data(), sim.modes().data(),
                         leader_scratch_.data());
}

void RunRecorder::RecordCsvRows(const sim::Simulation& sim) {
  const auto n = static_cast<std::size_t>(sim.world().count);
  const double t = sim.time();
  const std::int32_t* leaders = sim.leaders().data();
  const double* xs = sim.x().data();
  const double* ys = sim.y().data();
  const double* zs = sim.z().data();
  const core::Mode* modes = sim.modes().data();
  const std::uint8_t* following = sim.following().data();
  // trajectory rows "{:.4f},{},{:.5f},{:.5f},{:.5f},{},{}" with the exact
  // formatter; a row with a value it does not take goes through fmt
  char prefix[kMaxNumberChars + 1];
  char* prefix_end = WriteFixed(prefix, t, 4);
  *prefix_end++ = ',';
  const auto prefix_size = static_cast<std::size_t>(prefix_end - prefix);
  constexpr std::size_t kRowChars = 3 * kMaxNumberChars + 2 * 24 + 16 + 8;
  char* out = trajectory_buffer_.Reserve(n * (prefix_size + kRowChars));
  for (std::size_t i = 0; i < n; ++i) {
    const int leader = following[i] ? leaders[i] : -1;
    const char* mode = core::ModeName(modes[i]);
    if (!(std::fabs(xs[i]) < 0x1p40 && std::fabs(ys[i]) < 0x1p40 && std::fabs(zs[i]) < 0x1p40)) {
      trajectory_buffer_.Commit(out);
      const std::string row = fmt::format("{:.4f},{},{:.5f},{:.5f},{:.5f},{},{}\n", t, i, xs[i], ys[i], zs[i], mode, leader);
      trajectory_buffer_.Append(row);
      out = trajectory_buffer_.Reserve((n - i) * (prefix_size + kRowChars));
      continue;
    }
    std::memcpy(out, prefix, prefix_size);
    out += prefix_size;
    out = WriteInt(out, static_cast<std::int64_t>(i));
    *out++ = ',';
    out = WriteFixed(out, xs[i], 5);
    *out++ = ',';
    out = WriteFixed(out, ys[i], 5);
    *out++ = ',';
    out = WriteFixed(out, zs[i], 5);
    *out++ = ',';
    const std::size_t mode_size = std::strlen(mode);
    std::memcpy(out, mode, mode_size);
    out += mode_size;
    *out++ = ',';
    out = WriteInt(out, leader);
    *out++ = '\n';
  }
  trajectory_buffer_.Commit(out);
}

void RunRecorder::RecordTimeseriesRow(const sim::Simulation& sim) {
  const double t = sim.time();
  const sim::StepSummary& s = sim.last_summary();
  const bool fast = std::fabs(t) < 0x1p40 && std::fabs(s.formation_error_rms_m) < 0x1p40 &&
                    std::fabs(s.formation_error_max_m) < 0x1p40 &&
                    (!s.min_separation_m || std::fabs(*s.min_separation_m) < 0x1p40);
  if (fast) {
    char* ts = timeseries_buffer_.Reserve(5 * kMaxNumberChars + 8);
    ts = WriteFixed(ts, t, 4);
    *ts++ = ',';
    if (s.min_separation_m) ts = WriteFixed(ts, *s.min_separation_m, 6);
    *ts++ = ',';
    ts = WriteFixed(ts, s.formation_error_rms_m, 6);
    *ts++ = ',';
    ts = WriteFixed(ts, s.formation_error_max_m, 6);
    *ts++ = ',';
    ts = WriteInt(ts, messages_since_row_);
    timeseries_buffer_.Commit(ts);
  } else if (s.min_separation_m) {
    timeseries_buffer_.Append(fmt::format("{:.4f},{:.6f},{:.6f},{:.6f},{}", t, *s.min_separation_m,
                                          s.formation_error_rms_m, s.formation_error_max_m, messages_since_row_));
  } else {
    timeseries_buffer_.Append(fmt::format("{:.4f},,{:.6f},{:.6f},{}", t, s.formation_error_rms_m,
                                          s.formation_error_max_m, messages_since_row_));
  }
  // the swarm metrics, six decimals (WriteFixed takes every value they can have)
  char* sw = timeseries_buffer_.Reserve(kSwarmValues * (kMaxNumberChars + 1) + 1);
  if (s.swarm) {
    for (double v : SwarmValues(*s.swarm)) {
      *sw++ = ',';
      sw = WriteFixed(sw, v, 6);
    }
  } else {
    for (std::size_t k = 0; k < kSwarmValues; ++k) *sw++ = ',';
  }
  *sw++ = '\n';
  timeseries_buffer_.Commit(sw);
}

nlohmann::ordered_json RunRecorder::ReportData(const sim::Simulation& sim,
                                               const nlohmann::ordered_json& metrics) const {
  const sim::World& world = sim.world();
  // report data (docs/report-data.md)
  nlohmann::ordered_json data;
  data["format"] = "triflock-report/1";
  data["name"] = world.def.name;
  data["arena"] = {{"min", {world.def.arena.min.x, world.def.arena.min.y, world.def.arena.min.z}},
                   {"max", {world.def.arena.max.x, world.def.arena.max.y, world.def.arena.max.z}}};
  nlohmann::ordered_json obstacles = nlohmann::ordered_json::array();
  for (const sim::Box& b : world.def.obstacles) {
    obstacles.push_back({b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z});
  }
  data["obstacles"] = std::move(obstacles);
  data["uav_radius"] = world.def.uav.radius;
  data["sensors"] = {{"range", world.def.sensors.range}, {"fov_deg", world.def.sensors.fov_deg}};
  data["dt"] = world.def.sim.dt;
  nlohmann::ordered_json uavs = nlohmann::ordered_json::array();
  for (std::int32_t i = 0; i < world.count; ++i) {
    const bool leads = world.Relays(i);
    const std::int32_t leader = world.Link(i).leader;
    const bool follows = leader >= 0;
    uavs.push_back({{"id", i},
                    {"leader", leader},
                    {"role", leads && follows ? "both" : (follows ? "follower" : "leader")}});
  }
  data["uavs"] = std::move(uavs);
  nlohmann::ordered_json modes = nlohmann::ordered_json::array();
  for (int k = 0; k < core::kModeCount; ++k) modes.push_back(core::ModeName(static_cast<core::Mode>(k)));
  data["modes"] = std::move(modes);
  data["directions"] = core::kDirNames;  // the sensors, in core::Dir order
  data["frames"] = {{"count", frame_t_.size()},
                    {"stride", stride_},
                    {"t", frame_t_},
                    {"positions", Base64(frame_pos_.data(), frame_pos_.size() * sizeof(float))},
                    {"modes", Base64(frame_mode_.data(), frame_mode_.size())},
                    {"sensors", Base64(frame_sensors_.data(), frame_sensors_.size())},
                    {"linked", Base64(frame_linked_.data(), frame_linked_.size())}};
  data["series"] = {{"min_separation_m", frame_min_sep_},
                    {"formation_error_m", frame_formation_},
                    {"messages_per_s", frame_messages_per_s_}};
  data["metrics"] = metrics;
  data["events"] = report_events_;

  // what the UAVs with a planning map remember seeing occupied at the end
  // (docs/algorithm.md §12): the centres of their marked cells, float32 x, y, z,
  // at most kReportMemoryCells over the whole run (the lowest ids first)
  nlohmann::ordered_json memory = nlohmann::ordered_json::array();
  std::uint32_t budget = kReportMemoryCells;
  std::vector<float> centres;
  for (std::int32_t i = 0; i < world.count && budget > 0; ++i) {
    const core::PlanMap* map = sim.plan_map(i);
    if (!map) continue;
    centres.resize(static_cast<std::size_t>(map->ring_count) * 3);  // a mark a ring entry at most
    const std::uint32_t held = core::PlanMapMarks(*map, reinterpret_cast<float(*)[3]>(centres.data()), map->ring_count);
    const std::uint32_t kept = held < budget ? held : budget;
    // the newest marks when the budget cuts (they are the last of the ring)
    const float* first = centres.data() + static_cast<std::size_t>(held - kept) * 3;
    memory.push_back({{"uav", i},
                      {"cell_m", map->cell_m},
                      {"count", kept},
                      {"held", held},
                      {"cells", Base64(first, static_cast<std::size_t>(kept) * 3 * sizeof(float))}});
    budget -= kept;
  }
  data["memory"] = std::move(memory);

  return data;
}

void RunRecorder::Finish(const sim::Simulation& sim, double wall_time_s, bool interrupted) {
  FlushBuffers(true);
  const auto metrics = MetricsJson(sim.metrics(), wall_time_s, interrupted);
  AtomicFile resolved(dir_ / "scenario.resolved.yaml");
  resolved.Write(resolved_yaml_);
  AtomicFile report(dir_ / "report.html");
  report.Write(RenderReport(ReportData(sim, metrics)));
  AtomicFile metrics_file(dir_ / "metrics.json");
  metrics_file.Write(metrics.dump(2) + "\n");
  // every file is whole under its temporary name: close them all (a full disk
  // fails here), then rename them into place in the order of kRunFiles
  struct Pending {
    std::function<void()> close, commit;
    fs::path path;
  };
  std::vector<Pending> files;
  const auto add = [&files](auto* file) {
    if (file) files.push_back({[file] { file->Close(); }, [file] { file->Commit(); }, file->path()});
  };
  add(trajectory_ ? &*trajectory_ : nullptr);
  add(trajectory_h5_.get());
  add(events_ ? &*events_ : nullptr);
  add(&timeseries_);
  add(&resolved);
  add(&report);
  add(&metrics_file);
  for (const Pending& file : files) file.close();
  std::size_t placed = 0;
  try {
    for (; placed < files.size(); ++placed) files[placed].commit();
  } catch (const OutputError&) {
    // a folder without metrics.json is incomplete; take back what was put in place
    for (std::size_t k = 0; k < placed; ++k) {
      std::error_code ignored;
      fs::remove(files[k].path, ignored);
    }
    throw;
  }
}

}  // namespace triflock::io
