#include "triflock/io/trajectory_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>

#include <fmt/format.h>

#include "csv_lines.hpp"
#include "triflock/io/output_error.hpp"

namespace triflock::io {

namespace fs = std::filesystem;

namespace {

static_assert(std::is_same_v<hid_t, std::int64_t>);

// the columns, in the order of datasets_ (docs/report-data.md)
constexpr const char* kColumns[7] = {"t", "id", "x", "y", "z", "mode", "leader"};
constexpr std::size_t kFlushRows = 4 * kH5ChunkRows;  // whole chunks at a time
constexpr std::size_t kReadRows = 1 << 20;            // rows read at once

[[noreturn]] void Fail(const std::string& message) { throw std::runtime_error(message); }

// HDF5 prints its error stack to stderr by default; triflock reports its own errors
void QuietHdf5() {
  static const bool quiet = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)quiet;
}

// the innermost message of HDF5's error stack ("" when there is none)
std::string Hdf5Message() {
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &message);
  H5Eclear2(H5E_DEFAULT);
  return message;
}

// closes an HDF5 handle at the end of a scope
struct Handle {
  hid_t id = H5I_INVALID_HID;
  herr_t (*close)(hid_t) = nullptr;
  Handle(hid_t h, herr_t (*c)(hid_t)) : id(h), close(c) {}
  ~Handle() {
    if (id >= 0) close(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

hid_t FileType(std::size_t column) {
  switch (column) {
    case 0: return H5T_IEEE_F64LE;
    case 1: return H5T_STD_I32LE;
    case 2: case 3: case 4: return H5T_IEEE_F32LE;
    case 5: return H5T_STD_U8LE;
    default: return H5T_STD_I32LE;
  }
}

hid_t MemoryType(std::size_t column) {
  switch (column) {
    case 0: return H5T_NATIVE_DOUBLE;
    case 1: return H5T_NATIVE_INT32;
    case 2: case 3: case 4: return H5T_NATIVE_FLOAT;
    case 5: return H5T_NATIVE_UINT8;
    default: return H5T_NATIVE_INT32;
  }
}

bool WriteScalarAttribute(hid_t object, const char* name, hid_t file_type, hid_t memory_type, const void* value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (space.id < 0) return false;
  Handle attribute(H5Acreate2(object, name, file_type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return attribute.id >= 0 && H5Awrite(attribute.id, memory_type, value) >= 0;
}

// the mode names, index = mode value, as variable-length UTF-8 strings (h5py reads them as str)
bool WriteModeNames(hid_t dataset) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (type.id < 0 || H5Tset_size(type.id, H5T_VARIABLE) < 0 || H5Tset_cset(type.id, H5T_CSET_UTF8) < 0) return false;
  const hsize_t count = core::kModeCount;
  Handle space(H5Screate_simple(1, &count, nullptr), H5Sclose);
  if (space.id < 0) return false;
  Handle attribute(H5Acreate2(dataset, "names", type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return attribute.id >= 0 && H5Awrite(attribute.id, type.id, core::kModeNames) >= 0;
}

// --- csv

void ReadCsv(const fs::path& path, const std::function<void(const TrajectoryRow&)>& emit) {
  csv::Lines csv(path);
  if (!csv.Next()) csv.Error("empty file, expected a header line");
  std::vector<std::string_view> fields;
  csv::Split(csv.line, fields);
  const auto column = [&](std::string_view name, bool required) -> std::optional<std::size_t> {
    const auto it = std::find(fields.begin(), fields.end(), name);
    if (it == fields.end()) {
      if (required) csv.Error(fmt::format("header has no column '{}'", name));
      return std::nullopt;
    }
    return static_cast<std::size_t>(it - fields.begin());
  };
  const std::size_t ct = *column("t", true), cid = *column("id", true), cx = *column("x", true),
                    cy = *column("y", true), cz = *column("z", true), cleader = *column("leader", true);
  const std::optional<std::size_t> cmode = column("mode", false);
  const auto number = [&](std::size_t c, std::string_view name) {
    if (c >= fields.size()) csv.Error(fmt::format("missing field '{}'", name));
    const auto value = csv::ParseNumber(fields[c]);
    if (!value) csv.Error(fmt::format("field '{}' is not a number: '{}'", name, fields[c]));
    return *value;
  };
  TrajectoryRow row;
  while (csv.Next()) {
    csv::Split(csv.line, fields);
    const double id = number(cid, "id");
    if (id < 0 || id > 1e8 || id != std::floor(id)) csv.Error(fmt::format("bad UAV id {}", id));
    row.id = static_cast<std::int32_t>(id);
    row.t = number(ct, "t");
    row.x = number(cx, "x");
    row.y = number(cy, "y");
    row.z = number(cz, "z");
    const double leader = number(cleader, "leader");
    if (leader < -1 || leader > 1e8 || leader != std::floor(leader)) csv.Error(fmt::format("bad leader {}", leader));
    row.leader = static_cast<std::int32_t>(leader);
    row.mode = kUnknownMode;
    if (cmode && *cmode < fields.size()) {
      for (int k = 0; k < core::kModeCount; ++k) {
        if (fields[*cmode] == core::kModeNames[k]) row.mode = static_cast<std::uint8_t>(k);
      }
    }
    emit(row);
  }
}

// --- HDF5

void ReadH5(const fs::path& path, const std::function<void(const TrajectoryRow&)>& emit) {
  QuietHdf5();
  const auto fail = [&](std::string_view what) -> void {
    const std::string detail = Hdf5Message();
    Fail(fmt::format("{}: {}{}", path.string(), what, detail.empty() ? "" : fmt::format(" (HDF5: {})", detail)));
  };
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    std::error_code ec;
    if (!fs::exists(path, ec)) Fail(fmt::format("{}: cannot open (is this a triflock run folder?)", path.string()));
    Fail(fmt::format("{}: not an HDF5 file", path.string()));
  }
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (file.id < 0) fail("cannot open");
  std::vector<std::unique_ptr<Handle>> datasets;
  hsize_t rows = 0;
  for (std::size_t c = 0; c < std::size(kColumns); ++c) {
    if (H5Lexists(file.id, kColumns[c], H5P_DEFAULT) <= 0) {
      Fail(fmt::format("{}: no dataset '{}' (is this a triflock trajectory.h5?)", path.string(), kColumns[c]));
    }
    datasets.push_back(std::make_unique<Handle>(H5Dopen2(file.id, kColumns[c], H5P_DEFAULT), H5Dclose));
    if (datasets.back()->id < 0) fail(fmt::format("cannot open dataset '{}'", kColumns[c]));
    Handle space(H5Dget_space(datasets.back()->id), H5Sclose);
    hsize_t dims = 0;
    if (space.id < 0 || H5Sget_simple_extent_ndims(space.id) != 1) {
      Fail(fmt::format("{}: dataset '{}' is not one column", path.string(), kColumns[c]));
    }
    H5Sget_simple_extent_dims(space.id, &dims, nullptr);
    if (c == 0) rows = dims;
    if (dims != rows) {
      Fail(fmt::format("{}: dataset '{}' has {} rows, 't' has {}", path.string(), kColumns[c], dims, rows));
    }
  }
  std::vector<double> t(kReadRows), x(kReadRows), y(kReadRows), z(kReadRows);
  std::vector<std::int32_t> id(kReadRows), leader(kReadRows);
  std::vector<std::uint8_t> mode(kReadRows);
  void* buffers[7] = {t.data(), id.data(), x.data(), y.data(), z.data(), mode.data(), leader.data()};
  const hid_t memory_types[7] = {H5T_NATIVE_DOUBLE, H5T_NATIVE_INT32, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE,
                                 H5T_NATIVE_DOUBLE, H5T_NATIVE_UINT8, H5T_NATIVE_INT32};
  TrajectoryRow row;
  for (hsize_t start = 0; start < rows; start += kReadRows) {
    const hsize_t count = std::min<hsize_t>(kReadRows, rows - start);
    Handle memory(H5Screate_simple(1, &count, nullptr), H5Sclose);
    for (std::size_t c = 0; c < std::size(kColumns); ++c) {
      Handle space(H5Dget_space(datasets[c]->id), H5Sclose);
      if (space.id < 0 || memory.id < 0 ||
          H5Sselect_hyperslab(space.id, H5S_SELECT_SET, &start, nullptr, &count, nullptr) < 0 ||
          H5Dread(datasets[c]->id, memory_types[c], memory.id, space.id, H5P_DEFAULT, buffers[c]) < 0) {
        fail(fmt::format("cannot read dataset '{}'", kColumns[c]));
      }
    }
    for (std::size_t i = 0; i < count; ++i) {
      row.t = t[i];
      row.id = id[i];
      row.x = x[i];
      row.y = y[i];
      row.z = z[i];
      row.mode = mode[i] < core::kModeCount ? mode[i] : kUnknownMode;
      row.leader = leader[i];
      if (row.id < 0) Fail(fmt::format("{}: row {}: bad UAV id {}", path.string(), start + i, row.id));
      emit(row);
    }
  }
}

}  // namespace

Hdf5TrajectoryWriter::Hdf5TrajectoryWriter(fs::path path, std::int32_t uav_count, double dt, std::int32_t every)
    : path_(std::move(path)) {
  QuietHdf5();
  partial_ = path_;
  partial_ += ".partial";
  try {
    Create(uav_count, dt, every);
  } catch (...) {
    CloseHandles();
    std::error_code ignored;
    fs::remove(partial_, ignored);
    throw;
  }
  for (auto* column : {&x_, &y_, &z_}) column->reserve(kFlushRows);
  t_.reserve(kFlushRows);
  id_.reserve(kFlushRows);
  mode_.reserve(kFlushRows);
  leader_.reserve(kFlushRows);
}

void Hdf5TrajectoryWriter::Create(std::int32_t uav_count, double dt, std::int32_t every) {
  errno = 0;
  file_ = H5Fcreate(partial_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) Fail("cannot create");
  for (std::size_t c = 0; c < std::size(kColumns); ++c) {
    const hsize_t initial = 0, unlimited = H5S_UNLIMITED, chunk = kH5ChunkRows;
    Handle space(H5Screate_simple(1, &initial, &unlimited), H5Sclose);
    Handle create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    // no modification times in the datasets' headers: the same flight, the same bytes
    if (space.id < 0 || create.id < 0 || H5Pset_chunk(create.id, 1, &chunk) < 0 || H5Pset_shuffle(create.id) < 0 ||
        H5Pset_deflate(create.id, kH5DeflateLevel) < 0 || H5Pset_obj_track_times(create.id, false) < 0) {
      Fail("cannot create");
    }
    datasets_[c] = H5Dcreate2(file_, kColumns[c], FileType(c), space.id, H5P_DEFAULT, create.id, H5P_DEFAULT);
    if (datasets_[c] < 0) Fail("cannot create");
  }
  if (!WriteModeNames(datasets_[5]) ||
      !WriteScalarAttribute(file_, "uav_count", H5T_STD_I32LE, H5T_NATIVE_INT32, &uav_count) ||
      !WriteScalarAttribute(file_, "dt", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &dt) ||
      !WriteScalarAttribute(file_, "every", H5T_STD_I32LE, H5T_NATIVE_INT32, &every)) {
    Fail("cannot write");
  }
}

Hdf5TrajectoryWriter::~Hdf5TrajectoryWriter() {
  CloseHandles();
  if (!committed_) {
    std::error_code ignored;
    fs::remove(partial_, ignored);
  }
}

void Hdf5TrajectoryWriter::CloseHandles() noexcept {
  for (hid_t& dataset : datasets_) {
    if (dataset >= 0) H5Dclose(dataset);
    dataset = -1;
  }
  if (file_ >= 0) H5Fclose(file_);
  file_ = -1;
}

void Hdf5TrajectoryWriter::Fail(std::string_view action) const {
  const int saved = errno;
  const std::string detail = Hdf5Message();
  errno = saved;
  throw OutputError::FromErrno(partial_, detail.empty() ? std::string(action)
                                                        : fmt::format("{} (HDF5: {})", action, detail));
}

void Hdf5TrajectoryWriter::Append(double t, std::size_t n, const double* x, const double* y, const double* z,
                                  const core::Mode* modes, const std::int32_t* leaders) {
  std::size_t done = 0;
  while (done < n) {
    const std::size_t take = std::min(n - done, kFlushRows - t_.size());
    const std::size_t at = t_.size();
    t_.resize(at + take, t);
    id_.resize(at + take);
    x_.resize(at + take);
    y_.resize(at + take);
    z_.resize(at + take);
    mode_.resize(at + take);
    leader_.resize(at + take);
    for (std::size_t k = 0; k < take; ++k) {
      const std::size_t i = done + k;
      id_[at + k] = static_cast<std::int32_t>(i);
      x_[at + k] = static_cast<float>(x[i]);
      y_[at + k] = static_cast<float>(y[i]);
      z_[at + k] = static_cast<float>(z[i]);
      mode_[at + k] = static_cast<std::uint8_t>(modes[i]);
    }
    std::memcpy(leader_.data() + at, leaders + done, take * sizeof(std::int32_t));
    done += take;
    if (t_.size() == kFlushRows) Flush();
  }
}

void Hdf5TrajectoryWriter::Flush() {
  const hsize_t count = t_.size();
  if (count == 0) return;
  const hsize_t start = rows_written_, total = rows_written_ + count;
  const void* buffers[7] = {t_.data(), id_.data(), x_.data(), y_.data(), z_.data(), mode_.data(), leader_.data()};
  errno = 0;
  Handle memory(H5Screate_simple(1, &count, nullptr), H5Sclose);
  if (memory.id < 0) Fail("cannot write");
  for (std::size_t c = 0; c < std::size(kColumns); ++c) {
    if (H5Dset_extent(datasets_[c], &total) < 0) Fail("cannot write");
    Handle space(H5Dget_space(datasets_[c]), H5Sclose);
    if (space.id < 0 || H5Sselect_hyperslab(space.id, H5S_SELECT_SET, &start, nullptr, &count, nullptr) < 0 ||
        H5Dwrite(datasets_[c], MemoryType(c), memory.id, space.id, H5P_DEFAULT, buffers[c]) < 0) {
      Fail("cannot write");
    }
  }
  rows_written_ = total;
  t_.clear();
  id_.clear();
  x_.clear();
  y_.clear();
  z_.clear();
  mode_.clear();
  leader_.clear();
}

void Hdf5TrajectoryWriter::Close() {
  if (file_ < 0) return;
  Flush();
  errno = 0;
  bool ok = true;
  for (hid_t& dataset : datasets_) {
    ok = H5Dclose(dataset) >= 0 && ok;
    dataset = -1;
  }
  ok = H5Fflush(file_, H5F_SCOPE_LOCAL) >= 0 && ok;
  ok = H5Fclose(file_) >= 0 && ok;
  file_ = -1;
  if (!ok) Fail("cannot write");
}

void Hdf5TrajectoryWriter::Commit() {
  if (committed_) return;
  Close();
  std::error_code error;
  fs::rename(partial_, path_, error);
  if (error) throw OutputError(path_, error, "cannot rename into place");
  committed_ = true;
}

fs::path FindTrajectory(const fs::path& run_dir) {
  std::error_code ec;
  const fs::path csv = run_dir / kTrajectoryCsv;
  if (fs::exists(csv, ec)) return csv;
  const fs::path h5 = run_dir / kTrajectoryH5;
  if (fs::exists(h5, ec)) return h5;
  Fail(fmt::format("{}: cannot open (is this a triflock run folder? it has no {} or {}; a run with "
                   "output.trajectory: none writes neither)",
                   csv.string(), kTrajectoryCsv, kTrajectoryH5));
}

void ReadTrajectory(const fs::path& path, const std::function<void(const TrajectoryRow&)>& row) {
  if (path.extension() == ".h5") {
    ReadH5(path, row);
  } else {
    ReadCsv(path, row);
  }
}

}  // namespace triflock::io
