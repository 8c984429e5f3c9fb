// Outputs that cannot be written: `run`, `bench` and `plot` exit with 3 and
// one line naming the path and the system's error, and `run` leaves no
// metrics.json (README, "Exit status"; docs/robustness.md).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace triflock::test {
namespace {

fs::path Scenario(const std::string& name) { return fs::path(TRIFLOCK_SOURCE_DIR) / "scenarios" / (name + ".yaml"); }

// Every file below `dir`, as paths relative to it.
std::vector<std::string> FilesIn(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
    files.push_back(fs::relative(entry.path(), dir).string());
  }
  return files;
}

// stderr holds exactly one line.
void ExpectOneLine(const std::string& text) {
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.find('\n'), text.size() - 1) << text;
}

// Makes `dir` read-only; false (and writable again) when this user can write into it anyway.
bool MadeReadOnly(const fs::path& dir) {
  if (::chmod(dir.c_str(), 0555) != 0) return false;
  if (!std::ofstream(dir / "probe")) return true;
  fs::remove(dir / "probe");
  fs::permissions(dir, fs::perms::owner_all);
  return false;
}

TEST(OutputErrors, ReadOnlyFolderExitsThreeAndLeavesNothing) {
  const fs::path dir = ScratchDir("read-only") / "run";
  fs::create_directories(dir);
  // root writes anyway: then there is nothing to test here (the ENOTDIR test still runs)
  if (!MadeReadOnly(dir)) GTEST_SKIP() << "folder permissions are not enforced for this user (root)";
  Child child({"run", Scenario("free-space").string(), "-o", dir.string(), "-q"}, dir.parent_path() / "out");
  ASSERT_TRUE(child.Wait(std::chrono::seconds(60)));
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_EQ(child.exit_code(), 3);
  const std::string err = child.stderr_text();
  ExpectOneLine(err);
  EXPECT_NE(err.find(dir.string()), std::string::npos) << err;
  EXPECT_NE(err.find("Permission denied"), std::string::npos) << err;
  EXPECT_TRUE(FilesIn(dir).empty()) << FilesIn(dir).front();
  fs::remove_all(dir.parent_path());
}

TEST(OutputErrors, FolderUnderARegularFileExitsThree) {
  // ENOTDIR, for root too
  const fs::path scratch = ScratchDir("under-a-file");
  fs::create_directories(scratch);
  const fs::path file = scratch / "file.txt";
  std::ofstream(file) << "not a folder\n";
  const fs::path dir = file / "run";
  Child child({"run", Scenario("free-space").string(), "-o", dir.string(), "-q"}, scratch / "out");
  ASSERT_TRUE(child.Wait(std::chrono::seconds(60)));
  EXPECT_EQ(child.exit_code(), 3);
  const std::string err = child.stderr_text();
  ExpectOneLine(err);
  EXPECT_NE(err.find(dir.string()), std::string::npos) << err;
  EXPECT_NE(err.find("Not a directory"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "metrics.json"));
  EXPECT_EQ(ReadFile(file), "not a folder\n");
  fs::remove_all(scratch);
}

TEST(OutputErrors, BenchOnAFullDiskExitsThree) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path err_path = ScratchDir("bench-full").string() + ".stderr";
  const std::string cmd = std::string(TRIFLOCK_BINARY) +
                          " bench --uavs 30 --obstacles 10 --steps 2 --threads 1 >/dev/full 2>" + err_path.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const std::string err = ReadFile(err_path);
  ExpectOneLine(err);
  EXPECT_NE(err.find("stdout: cannot write: No space left on device"), std::string::npos) << err;
  fs::remove(err_path);
}

TEST(OutputErrors, PlotIntoAReadOnlyRunFolderExitsThree) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = ScratchDir("plot-read-only") / "run";
  Child run({"run", Scenario("free-space").string(), "-o", dir.string(), "-q"}, dir.parent_path() / "run");
  ASSERT_TRUE(run.Wait(std::chrono::seconds(60)));
  ASSERT_EQ(run.exit_code(), 0) << run.stderr_text();
  // root writes anyway: then there is nothing to test here (the ENOTDIR test still runs)
  if (!MadeReadOnly(dir)) GTEST_SKIP() << "folder permissions are not enforced for this user (root)";
  Child plot({"plot", dir.string()}, dir.parent_path() / "plot");
  ASSERT_TRUE(plot.Wait(std::chrono::seconds(60)));
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_EQ(plot.exit_code(), 3);
  const std::string err = plot.stderr_text();
  ExpectOneLine(err);
  EXPECT_NE(err.find(dir.string()), std::string::npos) << err;
  EXPECT_NE(err.find("Permission denied"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "topview.png"));
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace triflock::test
