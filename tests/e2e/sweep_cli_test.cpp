// `triflock worlds` and `triflock sweep` from the command line (docs/worlds.md).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "triflock/io/sweep.hpp"

namespace triflock::test {
namespace {

// three tiny worlds, written once for every test here
const fs::path& TinyWorlds() {
  static const fs::path dir = GeneratedWorlds("sweep-worlds", 3);
  return dir;
}

TEST(WorldsCli, SameArgumentsSameBytes) {
  const fs::path a = ScratchDir("worlds-a"), b = ScratchDir("worlds-b");
  for (const fs::path& d : {a, b}) {
    ASSERT_EQ(Triflock({"worlds", "--count", "4", "--seed", "9", "--uavs", "3,5", "--kinds", "walls,cups", "-o",
                        d.string()},
                       ScratchDir("worlds-log") / "log"),
              0);
  }
  const auto csv = Lines(ReadFile(a / "worlds.csv"));
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(csv[0], "name,uavs,kind,optimum_m");
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const auto f = Split(csv[i]);
    ASSERT_EQ(f.size(), 4u);
    EXPECT_TRUE(f[2] == "walls" || f[2] == "cups") << csv[i];
    EXPECT_TRUE(f[1] == "3" || f[1] == "5") << csv[i];
    EXPECT_EQ(ReadFile(a / (f[0] + ".yaml")), ReadFile(b / (f[0] + ".yaml")));
    EXPECT_FALSE(ReadFile(a / (f[0] + ".yaml")).empty());
  }
  EXPECT_EQ(ReadFile(a / "worlds.csv"), ReadFile(b / "worlds.csv"));
  EXPECT_EQ(Triflock({"worlds", "--count", "1", "--seed", "1", "--kinds", "jungle", "-o", a.string()}, a / "bad"), 2);
}

TEST(SweepCli, WritesARowARunAndASummary) {
  const fs::path out = ScratchDir("sweep-out");
  const int code = Triflock({"sweep", TinyWorlds().string(), "--seeds", "1..2", "-j", "2", "--keep", "all", "-o",
                             out.string()},
                            out.string() + "-log");
  EXPECT_TRUE(code == 0 || code == 1) << code;
  const auto lines = Lines(ReadFile(out / "sweep.csv"));
  ASSERT_EQ(lines.size(), 7u);  // 3 worlds x 2 seeds
  EXPECT_EQ(lines[0], std::string(io::kSweepCsvHeader));
  const auto worlds = Lines(ReadFile(TinyWorlds() / "worlds.csv"));
  bool all_ok = true;
  for (std::size_t k = 0; k < 6; ++k) {
    const auto f = Split(lines[k + 1]);
    ASSERT_EQ(f.size(), 15u) << lines[k + 1];
    const auto w = Split(worlds[k / 2 + 1]);
    EXPECT_EQ(f[0], w[0]);                          // scenarios in name order ...
    EXPECT_EQ(f[1], std::to_string(k % 2 + 1));     // ... then seeds ascending
    EXPECT_EQ(f[4], "3");                           // uav_count
    EXPECT_EQ(f[11], w[3]);                         // optimum_m from worlds.csv
    EXPECT_EQ(f[3] == "1", f[2] == "0");            // success iff exit 0
    all_ok = all_ok && f[3] == "1";
    if (!f[10].empty()) EXPECT_FALSE(f[12].empty());  // a path ratio where the leader's path is known
    EXPECT_TRUE(fs::exists(out / "runs" / (f[0] + "-s" + f[1]) / "metrics.json"));  // --keep all
  }
  EXPECT_EQ(code, all_ok ? 0 : 1);
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["runs"], 6);
  EXPECT_TRUE(summary.contains("success_rate"));
  EXPECT_TRUE(summary["contacts"].contains("uav_obstacle"));
  EXPECT_TRUE(summary["path_ratio"].contains("p90"));
  EXPECT_EQ(summary["by_uavs"]["3"]["runs"], 6);
}

TEST(SweepCli, RowsDoNotDependOnJobs) {
  auto table = [](int jobs) {
    const fs::path out = ScratchDir("sweep-j" + std::to_string(jobs));
    Triflock({"sweep", TinyWorlds().string(), "-j", std::to_string(jobs), "--keep", "none", "-o", out.string()},
             out.string() + "-log");
    EXPECT_FALSE(fs::exists(out / "runs"));  // --keep none
    std::string rows;
    for (const std::string& line : Lines(ReadFile(out / "sweep.csv"))) rows += line.substr(0, line.rfind(',')) + "\n";
    return rows;  // without wall_time_s
  };
  const std::string one = table(1);
  EXPECT_EQ(Lines(one).size(), 4u);
  EXPECT_EQ(one, table(3));
}

TEST(SweepCli, FailedRunsExitOneAndAreKept) {
  const fs::path out = ScratchDir("sweep-fail");
  EXPECT_EQ(Triflock({"sweep", TinyWorlds().string(), "--set", "sim.max_time=1", "-o", out.string()},
                     out.string() + "-log"),
            1);
  const auto lines = Lines(ReadFile(out / "sweep.csv"));
  ASSERT_EQ(lines.size(), 4u);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto f = Split(lines[k]);
    EXPECT_EQ(f[2], "1");
    EXPECT_EQ(f[3], "0");
    EXPECT_TRUE(f[8].empty());  // no time to goal
    EXPECT_TRUE(fs::exists(out / "runs" / (f[0] + "-s" + f[1]) / "trajectory.csv"));  // --keep failed
  }
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["succeeded"], 0);
  EXPECT_EQ(summary["failures"]["team_goal_not_reached"], 3);
}

TEST(SweepCli, BadInputExitsTwo) {
  const fs::path out = ScratchDir("sweep-bad");
  EXPECT_EQ(Triflock({"sweep", (out / "missing.yaml").string(), "-o", out.string()}, out.string() + "-1"), 2);
  EXPECT_EQ(Triflock({"sweep", TinyWorlds().string(), "--seeds", "5..2", "-o", out.string()}, out.string() + "-2"), 2);
  EXPECT_EQ(Triflock({"sweep", TinyWorlds().string(), "--set", "swarm.count=0", "-o", out.string()},
                     out.string() + "-3"),
            2);
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
}

TEST(SweepCli, AnOutputThatCannotBeMadeExitsThreeNamingIt) {
  const fs::path dir = ScratchDir("sweep-unwritable");
  fs::create_directories(dir);
  { std::ofstream(dir / "file") << "not a folder\n"; }
  ASSERT_TRUE(fs::is_regular_file(dir / "file"));
  const fs::path out = dir / "file" / "out";
  EXPECT_EQ(Triflock({"sweep", TinyWorlds().string(), "-o", out.string()}, dir / "log"), 3);
  EXPECT_NE(ReadFile(dir / "log.stderr").find(out.string()), std::string::npos) << ReadFile(dir / "log.stderr");
}

TEST(SweepLib, LeaderPathStopsAtTheGivenTime) {
  const fs::path dir = ScratchDir("sweep-path");
  fs::create_directories(dir);
  std::ofstream(dir / "trajectory.csv") << "t,id,x,y,z,mode,leader\n"
                                           "0.0000,0,0,0,0,cruise,-1\n"
                                           "0.0000,1,5,5,5,cruise,0\n"
                                           "1.0000,0,3,4,0,cruise,-1\n"
                                           "1.0000,10,9,9,9,cruise,0\n"
                                           "2.0000,0,3,4,2,cruise,-1\n"
                                           "3.0000,0,100,4,2,cruise,-1\n";
  EXPECT_DOUBLE_EQ(*io::LeaderPathLength(dir / "trajectory.csv", 2.0), 7.0);
  EXPECT_DOUBLE_EQ(*io::LeaderPathLength(dir / "trajectory.csv", 0.5), 0.0);
  EXPECT_FALSE(io::LeaderPathLength(dir / "none.csv", 1.0));
  EXPECT_EQ(io::ParseSeedRange("3..5"), (std::pair<std::uint64_t, std::uint64_t>{3, 5}));
  EXPECT_EQ(io::ParseSeedRange("7"), (std::pair<std::uint64_t, std::uint64_t>{7, 7}));
  EXPECT_THROW(io::ParseSeedRange("a..b"), std::invalid_argument);
}

}  // namespace
}  // namespace triflock::test
