#include "triflock/io/output_error.hpp"

#include <cerrno>

#include <fmt/format.h>

namespace triflock::io {

OutputError::OutputError(std::filesystem::path in_path, std::error_code in_error, std::string_view action)
    : std::runtime_error(fmt::format("{}: {}: {}", in_path.string(), action, in_error.message())),
      path(std::move(in_path)),
      error(in_error) {}

OutputError OutputError::FromErrno(std::filesystem::path path, std::string_view action) {
  // an I/O call that failed without saying why (errno 0) is reported as an I/O error
  const int code = errno != 0 ? errno : EIO;
  return OutputError(std::move(path), std::error_code(code, std::generic_category()), action);
}

}  // namespace triflock::io
