// A run's trajectory file (docs/report-data.md, "Trajectory files"): trajectory.csv or
// trajectory.h5, the rows t, id, x, y, z, mode, leader. The HDF5 writer appends as the flight
// goes; the reader reads either format (triflock plot and the tests use it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

#include "triflock/core/controller.hpp"  // core::Mode

namespace triflock::io {

inline constexpr std::string_view kTrajectoryCsv = "trajectory.csv";
inline constexpr std::string_view kTrajectoryH5 = "trajectory.h5";

// The HDF5 layout (docs/report-data.md): one extendible dataset per column, chunked along the
// rows, byte-shuffled and deflated.
inline constexpr std::size_t kH5ChunkRows = 1 << 16;  // rows per chunk (256 KiB of float32)
inline constexpr unsigned kH5DeflateLevel = 1;        // zlib level: the fastest

// One row. `mode` indexes core::ModeName (kUnknownMode: a csv without a known mode name);
// `leader` is -1 for none.
struct TrajectoryRow {
  double t = 0;
  std::int32_t id = 0;
  double x = 0, y = 0, z = 0;
  std::uint8_t mode = 0;
  std::int32_t leader = -1;
};
inline constexpr std::uint8_t kUnknownMode = 0xff;

// trajectory.h5 written under "<path>.partial" and renamed to `path` by Commit(), like
// AtomicFile (run_output.hpp): a run that stops early or fails leaves no trajectory.h5. Every
// HDF5 failure throws OutputError naming the partial file.
class Hdf5TrajectoryWriter {
 public:
  // `uav_count`, `dt` and `every` are written as attributes of the file.
  Hdf5TrajectoryWriter(std::filesystem::path path, std::int32_t uav_count, double dt, std::int32_t every);
  ~Hdf5TrajectoryWriter();  // closes and removes the partial file unless committed
  Hdf5TrajectoryWriter(const Hdf5TrajectoryWriter&) = delete;
  Hdf5TrajectoryWriter& operator=(const Hdf5TrajectoryWriter&) = delete;

  // One recorded step: n UAVs at time t; leaders[i] is already -1 for a UAV that follows no one.
  void Append(double t, std::size_t n, const double* x, const double* y, const double* z, const core::Mode* modes,
              const std::int32_t* leaders);
  void Close();   // writes what is buffered and closes the file (a full disk shows here at the latest)
  void Commit();  // Close() if still open, then rename into place

  const std::filesystem::path& path() const { return path_; }

 private:
  void Create(std::int32_t uav_count, double dt, std::int32_t every);
  void Flush();
  void CloseHandles() noexcept;
  [[noreturn]] void Fail(std::string_view action) const;

  std::filesystem::path path_;
  std::filesystem::path partial_;
  std::int64_t file_ = -1;                 // hid_t
  std::int64_t datasets_[7] = {-1, -1, -1, -1, -1, -1, -1};
  std::uint64_t rows_written_ = 0;
  std::vector<double> t_;
  std::vector<std::int32_t> id_;
  std::vector<float> x_, y_, z_;
  std::vector<std::uint8_t> mode_;
  std::vector<std::int32_t> leader_;
  bool committed_ = false;
};

// The trajectory file of a run folder: trajectory.csv when there is one, else trajectory.h5.
// Throws std::runtime_error when there is neither.
std::filesystem::path FindTrajectory(const std::filesystem::path& run_dir);

// Calls `row` for each row of `path`, in file order, reading csv or HDF5 by the file's extension
// (".h5"). Throws std::runtime_error naming the file (and the line of a csv) on a file that
// cannot be read or is not a triflock trajectory.
void ReadTrajectory(const std::filesystem::path& path, const std::function<void(const TrajectoryRow&)>& row);

}  // namespace triflock::io
