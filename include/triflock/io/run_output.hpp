// The files of one run folder (README, "What a run folder holds"): trajectory.csv or
// trajectory.h5, metrics.json, events.jsonl, timeseries.csv, scenario.resolved.yaml and
// report.html; the scenario's `output` section says which are written and how often
// (docs/report-data.md, "What `output` changes").
//
// Every file is written under a temporary name and renamed into place when it
// is complete, metrics.json last, so a crash, a kill or a full disk never
// leaves a truncated file that passes for a whole one, and a folder with
// metrics.json is complete (docs/robustness.md). What cannot be written
// throws OutputError (output_error.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "triflock/io/output_error.hpp"
#include "triflock/sim/config.hpp"
#include "triflock/sim/simulation.hpp"

namespace triflock::io {

// The files of a run folder, in the order RunRecorder::Finish puts them in
// place: metrics.json last, its presence meaning the folder is complete.
// A file that the run's `output` leaves out is not written at all.
inline constexpr std::array<std::string_view, 7> kRunFiles = {
    "trajectory.csv", "trajectory.h5", "events.jsonl", "timeseries.csv", "scenario.resolved.yaml", "report.html",
    "metrics.json"};

// The swarm metrics' names in the order of metrics.json's `swarm` and of timeseries.csv's
// last columns (docs/metrics.md).
inline constexpr std::array<std::string_view, 12> kSwarmMetricNames = {
    "safety",   "order",    "union",    "connectivity", "obstacle_safety", "phi_vel",
    "phi_corr", "phi_coll", "phi_wall", "phi_disc",     "phi_cluster",     "fitness"};

class Hdf5TrajectoryWriter;  // trajectory_file.hpp

// Creates the run folder `dir` if need be and removes the files of an earlier
// run from it (kRunFiles), so that a reused folder never keeps old results.
void PrepareRunFolder(const std::filesystem::path& dir);

// A file written under "<name>.partial" and renamed to <name> by Commit().
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();  // removes the partial file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(std::string_view bytes);
  void Close();   // flush and close the partial file (a full disk shows here at the latest)
  void Commit();  // Close() if still open, then rename into place

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path partial_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Writes `bytes` to `path` atomically.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view bytes);

// metrics.json content (the README's names, plus triflock's extras).
nlohmann::ordered_json MetricsJson(const sim::Metrics& metrics, double wall_time_s, bool interrupted);

// A growable text buffer written to without zero-filling (the per-step files).
class TextBuffer {
 public:
  // Room for `bytes` more; write there, then Commit the end of what was written.
  char* Reserve(std::size_t bytes);
  void Commit(const char* end) { size_ = static_cast<std::size_t>(end - data_.get()); }
  void Append(std::string_view text);
  std::string_view view() const { return {data_.get(), size_}; }
  std::size_t size() const { return size_; }
  void clear() { size_ = 0; }

 private:
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

// Records a run step by step and writes its folder, as `output` says: the trajectory as csv,
// HDF5 or not at all, its rows and timeseries.csv's at the initial state and every
// `output.every`-th step, events.jsonl or not. report.html and metrics.json never depend on it.
class RunRecorder {
 public:
  RunRecorder(std::filesystem::path dir, std::string resolved_yaml, const sim::OutputDef& output = {});
  ~RunRecorder();

  // Call once before the first step and after every step.
  void Record(const sim::Simulation& sim);
  // Writes the remaining files and renames every file into place, in the
  // order of kRunFiles; if one cannot be written, none is left in place.
  void Finish(const sim::Simulation& sim, double wall_time_s, bool interrupted);

 private:
  void FlushBuffers(bool force);
  void KeepFrame(const sim::Simulation& sim);
  void RecordCsvRows(const sim::Simulation& sim);
  void RecordH5Rows(const sim::Simulation& sim);
  void RecordTimeseriesRow(const sim::Simulation& sim);
  nlohmann::ordered_json ReportData(const sim::Simulation& sim, const nlohmann::ordered_json& metrics) const;

  std::filesystem::path dir_;
  std::string resolved_yaml_;
  sim::OutputDef output_;
  std::optional<AtomicFile> trajectory_;               // trajectory.csv
  std::unique_ptr<Hdf5TrajectoryWriter> trajectory_h5_;  // trajectory.h5
  std::optional<AtomicFile> events_;
  AtomicFile timeseries_;
  std::int64_t steps_seen_ = 0;           // Record calls so far: the step index of the next one
  std::int64_t messages_since_row_ = 0;   // timeseries.csv's messages_sent: since the row before
  std::vector<std::int32_t> leader_scratch_;
  TextBuffer trajectory_buffer_;
  std::string events_buffer_;
  TextBuffer timeseries_buffer_;

  // report frames, decimated in time (never in UAVs) to a fixed budget
  std::int64_t stride_ = 1;
  std::int64_t frames_seen_ = 0;
  std::vector<double> frame_t_;
  std::vector<float> frame_pos_;
  std::vector<std::uint8_t> frame_mode_;
  std::vector<std::uint8_t> frame_sensors_;
  std::vector<std::uint8_t> frame_linked_;
  std::vector<nlohmann::ordered_json> frame_min_sep_;
  std::vector<double> frame_formation_;
  std::vector<double> frame_messages_per_s_;
  std::int64_t messages_since_frame_ = 0;
  double last_frame_t_ = 0.0;
  nlohmann::ordered_json report_events_ = nlohmann::ordered_json::array();
};

}  // namespace triflock::io
