// Starting the triflock binary from a test: fork and exec without a shell, so
// that the test knows the child's pid (to signal it) and its wall time.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace triflock::test {

namespace fs = std::filesystem;

// The test process's folder under the system temp folder, removed at exit when empty.
inline const fs::path& ScratchRoot() {
  struct Root {
    fs::path path;
    ~Root() {
      std::error_code ec;
      fs::remove(path, ec);  // fails, and keeps it, when a failed test left files to look at
    }
  };
  static const Root root{fs::temp_directory_path() / ("triflock-test-" + std::to_string(::getpid()))};
  return root.path;
}

// A per-process scratch folder under the system temp folder.
inline fs::path ScratchDir(const std::string& name) {
  const fs::path dir = ScratchRoot() / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

inline std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A running triflock; stdout and stderr go to files next to each other.
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& output_prefix)
      : out_(output_prefix.string() + ".stdout"), err_(output_prefix.string() + ".stderr") {
    fs::create_directories(output_prefix.parent_path());
    std::vector<std::string> argv_text{TRIFLOCK_BINARY};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    start_ = std::chrono::steady_clock::now();
    pid_ = ::fork();
    if (pid_ == 0) {
      const int out = ::open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0) ::_exit(126);
      ::dup2(out, STDOUT_FILENO);
      ::dup2(err, STDERR_FILENO);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      Wait();
    }
  }

  pid_t pid() const { return pid_; }
  void Signal(int sig) const { ::kill(pid_, sig); }

  // Waits at most `limit`; returns false (the child still running) on timeout.
  bool Wait(std::chrono::duration<double> limit = std::chrono::hours(1)) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (!reaped_) {
      int status = 0;
      const pid_t got = ::waitpid(pid_, &status, WNOHANG);
      if (got == pid_) {
        reaped_ = true;
        wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        signalled_ = WIFSIGNALED(status);
        break;
      }
      if (got < 0 || std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
  }

  int exit_code() const { return exit_code_; }
  bool signalled() const { return signalled_; }  // killed by a signal it did not handle
  double wall_s() const { return wall_s_; }      // from fork to exit
  std::string stdout_text() const { return ReadFile(out_); }
  std::string stderr_text() const { return ReadFile(err_); }

 private:
  std::string out_;
  std::string err_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  bool signalled_ = false;
  int exit_code_ = -1;
  double wall_s_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// Sanitizer builds are several times slower: time bounds meant as failure
// guards for the release binary are scaled for them.
constexpr double kSlowdown =
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    10.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
    10.0;
#else
    1.0;
#endif
#else
    1.0;
#endif

}  // namespace triflock::test
