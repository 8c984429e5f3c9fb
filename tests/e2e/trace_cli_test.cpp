// `triflock run --trace FILE` and `triflock replay FILE` from the command line
// (docs/onboard.md, "Trace and replay").
#include <fstream>

#include <gtest/gtest.h>

#include "process.hpp"

namespace {

using namespace triflock::test;

fs::path ShippedScenario(const std::string& name) {
  return fs::path(TRIFLOCK_SOURCE_DIR) / "scenarios" / (name + ".yaml");
}

TEST(TraceCli, ARecordedRunReplaysIdentical) {
  const fs::path scratch = ScratchDir("trace-cli");
  const fs::path trace = scratch / "paper.trace";
  Child run({"run", ShippedScenario("paper-five-uavs").string(), "-o", (scratch / "run").string(), "-q", "--trace",
             trace.string()},
            scratch / "run-out");
  ASSERT_TRUE(run.Wait(std::chrono::seconds(120)));
  EXPECT_EQ(run.exit_code(), 0) << run.stderr_text();
  ASSERT_TRUE(fs::exists(trace));
  EXPECT_FALSE(fs::exists(trace.string() + ".partial"));
  Child replay({"replay", trace.string()}, scratch / "replay-out");
  ASSERT_TRUE(replay.Wait(std::chrono::seconds(120)));
  EXPECT_EQ(replay.exit_code(), 0) << replay.stderr_text();
  EXPECT_NE(replay.stdout_text().find("identical"), std::string::npos) << replay.stdout_text();
  EXPECT_NE(replay.stdout_text().find("5 UAVs"), std::string::npos) << replay.stdout_text();
  fs::remove_all(scratch);
}

TEST(TraceCli, ATraceThatCannotBeWrittenExitsThreeNamingIt) {
  const fs::path scratch = ScratchDir("trace-cli-unwritable");
  fs::create_directories(scratch);
  const fs::path file = scratch / "file.txt";
  std::ofstream(file) << "not a folder\n";
  const fs::path trace = file / "run.trace";
  Child run({"run", ShippedScenario("free-space").string(), "-o", (scratch / "run").string(), "-q", "--trace",
             trace.string()},
            scratch / "out");
  ASSERT_TRUE(run.Wait(std::chrono::seconds(60)));
  EXPECT_EQ(run.exit_code(), 3);
  EXPECT_NE(run.stderr_text().find(trace.string()), std::string::npos) << run.stderr_text();
  EXPECT_FALSE(fs::exists(scratch / "run" / "metrics.json"));
  fs::remove_all(scratch);
}

TEST(TraceCli, ReplayingAFileThatIsNoTraceExitsTwo) {
  const fs::path scratch = ScratchDir("trace-cli-foreign");
  fs::create_directories(scratch);
  const fs::path file = scratch / "not.trace";
  std::ofstream(file) << "format: triflock/1\n";
  Child replay({"replay", file.string()}, scratch / "out");
  ASSERT_TRUE(replay.Wait(std::chrono::seconds(60)));
  EXPECT_EQ(replay.exit_code(), 2);
  EXPECT_NE(replay.stderr_text().find("not a triflock trace"), std::string::npos) << replay.stderr_text();
  fs::remove_all(scratch);
}

}  // namespace
