// An output that cannot be written: a folder that cannot be created, a file
// that cannot be opened, written, flushed or renamed (no permission, disk
// full). The command line exits with status 3 on it (README, "Exit status").
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace triflock::io {

class OutputError : public std::runtime_error {
 public:
  // what() is "PATH: ACTION: the system's error", e.g.
  //   runs/demo/trajectory.csv.partial: cannot write: Permission denied
  OutputError(std::filesystem::path path, std::error_code error, std::string_view action = "cannot write");
  // The same with the error in errno.
  static OutputError FromErrno(std::filesystem::path path, std::string_view action = "cannot write");

  std::filesystem::path path;
  std::error_code error;
};

}  // namespace triflock::io
