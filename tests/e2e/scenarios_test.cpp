// End to end: the triflock command line flies every shipped scenario and the
// run folder holds what the README promises.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string stderr_text;
};

fs::path Scenario(const std::string& name) { return fs::path(TRIFLOCK_SOURCE_DIR) / "scenarios" / (name + ".yaml"); }

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("triflock-e2e-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

Result RunCli(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("triflock-e2e-stderr-" + std::to_string(::getpid()));
  const std::string cmd = std::string(TRIFLOCK_BINARY) + " " + args + " 2>" + err.string() + " >/dev/null";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.stderr_text = ss.str();
  return r;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Row {
  double t, x, y, z;
  int id, leader;
  std::string mode;
};

std::vector<Row> ReadTrajectory(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,id,x,y,z,mode,leader");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f[7];
    for (auto& s : f) std::getline(ss, s, ',');
    rows.push_back({std::stod(f[0]), std::stod(f[2]), std::stod(f[3]), std::stod(f[4]), std::stoi(f[1]), std::stoi(f[6]), f[5]});
  }
  return rows;
}

// Flies a shipped scenario once per test binary run and caches the folder.
const fs::path& Flown(const std::string& name) {
  static std::map<std::string, fs::path> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const fs::path dir = FreshDir(name);
  const Result r = RunCli("run " + Scenario(name).string() + " -o " + dir.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.stderr_text;
  return cache.emplace(name, dir).first->second;
}

void ExpectAccomplished(const std::string& name, int uavs) {
  const fs::path& dir = Flown(name);
  for (const char* f : {"metrics.json", "trajectory.csv", "events.jsonl", "scenario.resolved.yaml", "report.html"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << name << " lacks " << f;
  }
  const auto m = ReadJson(dir / "metrics.json");
  EXPECT_TRUE(m["success"].get<bool>()) << name;
  EXPECT_EQ(m["uav_count"].get<int>(), uavs);
  EXPECT_EQ(m["collisions"]["uav_obstacle"].get<int>(), 0) << name;
  EXPECT_EQ(m["collisions"]["uav_uav"].get<int>(), 0) << name;
  EXPECT_FALSE(m["time_to_goal_s"].is_null()) << name;
  EXPECT_FALSE(m["completion_time_s"].is_null()) << name;
  EXPECT_GT(m["min_separation_m"].get<double>(), 0.2) << name;  // more than two radii
  EXPECT_GE(m["min_clearance_m"].get<double>(), 0.1) << name;   // more than one radius
  EXPECT_GT(m["messages"]["sent"].get<int>(), 0) << name;
  EXPECT_EQ(m["messages"]["bytes"].get<int>(), m["messages"]["sent"].get<int>() * 24) << name;
  for (const char* key : {"steps", "sim_time_s", "path_length_m", "formation_error_m", "follower_wait_s", "wall_time_s"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_TRUE(m["faults"].contains("nan_readings")) << name;
  EXPECT_FALSE(m.contains("sensor_faults")) << name;  // each figure once: faults.nan_readings
}

std::set<std::string> ModesOf(const std::vector<Row>& rows, int id) {
  std::set<std::string> modes;
  for (const Row& r : rows) {
    if (r.id == id) modes.insert(r.mode);
  }
  return modes;
}

TEST(Scenarios, PaperFiveUavs) {
  ExpectAccomplished("paper-five-uavs", 5);
  const auto rows = ReadTrajectory(Flown("paper-five-uavs") / "trajectory.csv");
  // the leader ends at its individual goal underneath the table (12, 0, 0.3)
  const Row* last0 = nullptr;
  for (const Row& r : rows) {
    if (r.id == 0) last0 = &r;
  }
  ASSERT_NE(last0, nullptr);
  EXPECT_NEAR(last0->x, 12.0, 0.1);
  EXPECT_NEAR(last0->y, 0.0, 0.1);
  EXPECT_NEAR(last0->z, 0.3, 0.1);
  EXPECT_LT(last0->z, 0.7);  // below the table top
  // five UAVs in two triangles sharing a vertex: 0 leads 1, 2; 1 leads 3, 4
  std::map<int, int> leader;
  for (const Row& r : rows) {
    if (r.t == 0.0) leader[r.id] = r.leader;
  }
  EXPECT_EQ(leader[0], -1);
  EXPECT_EQ(leader[1], 0);
  EXPECT_EQ(leader[2], 0);
  EXPECT_EQ(leader[3], 1);
  EXPECT_EQ(leader[4], 1);
  // followers waited while the leader avoided, then boosted (Fig. 4)
  const auto m = ReadJson(Flown("paper-five-uavs") / "metrics.json");
  EXPECT_GT(m["follower_wait_s"]["max"].get<double>(), 1.0);
  EXPECT_TRUE(ModesOf(rows, 3).count("boost"));
  EXPECT_TRUE(ModesOf(rows, 0).count("avoid_easy"));
}

TEST(Scenarios, FreeSpaceShortestPathAndTriangles) {
  ExpectAccomplished("free-space", 5);
  const auto rows = ReadTrajectory(Flown("free-space") / "trajectory.csv");
  // leader path within 2% of the shortest six-direction (Manhattan) path
  double path = 0;
  const Row* prev = nullptr;
  std::map<int, const Row*> last;
  for (const Row& r : rows) {
    if (r.id == 0) {
      if (prev) path += std::abs(r.x - prev->x) + std::abs(r.y - prev->y) + std::abs(r.z - prev->z);
      prev = &r;
    }
    last[r.id] = &r;
  }
  const double manhattan = 10.0 + 1.5 + 0.4;  // (0, 0, 1.2) -> (10, 1.5, 1.6)
  EXPECT_LE(path, manhattan * 1.02);
  EXPECT_GE(path, manhattan - 0.2);  // within accuracy of the goal on each axis
  // followers end on their slots: every triangle side within 5% of the spacing
  auto dist = [&](int a, int b) {
    const Row* p = last[a];
    const Row* q = last[b];
    return std::sqrt((p->x - q->x) * (p->x - q->x) + (p->y - q->y) * (p->y - q->y) + (p->z - q->z) * (p->z - q->z));
  };
  for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}, {1, 3}, {1, 4}, {3, 4}}) {
    EXPECT_NEAR(dist(a, b), 1.0, 0.05) << a << "-" << b;
  }
}

TEST(Scenarios, WallEasySideStepsHalfTheSpacing) {
  ExpectAccomplished("wall-easy", 5);
  const auto rows = ReadTrajectory(Flown("wall-easy") / "trajectory.csv");
  EXPECT_TRUE(ModesOf(rows, 0).count("avoid_easy"));
  double max_side = 0;
  for (const Row& r : rows) {
    if (r.id == 0) max_side = std::max(max_side, std::abs(r.y));
  }
  EXPECT_GE(max_side, 1.5);  // round the wall's end (the side-step rule itself: tests/core)
}

// Forty UAVs (eight rows) behind one wall in a wide arena: when the leader
// reaches the goal the rear rows' held slots lie in and against the wall it
// flew past. Each of those followers settles once it has gone round the wall
// near its slot without getting closer, so the mission completes (it did not
// before the settle rule: four UAVs circled the wall until the time ran out).
TEST(Scenarios, LargeFormationSettlesWhereItsSlotIsAgainstAWall) {
  const fs::path dir = FreshDir("wall-easy-40");
  const Result r = RunCli("run " + Scenario("wall-easy").string() + " -o " + dir.string() +
                          " --quiet --set arena.min=[-40,-40,0] --set arena.max=[40,40,6] --set swarm.count=40");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto m = ReadJson(dir / "metrics.json");
  EXPECT_TRUE(m["success"].get<bool>());
  EXPECT_EQ(m["goals_reached"].get<int>(), 40);
  EXPECT_EQ(m["collisions"]["uav_obstacle"].get<int>(), 0);
  EXPECT_EQ(m["collisions"]["uav_uav"].get<int>(), 0);
  // every UAV ends in the clear, none inside the wall's slab (x 5.95..6.05, |y| <= 1.5)
  const auto rows = ReadTrajectory(dir / "trajectory.csv");
  ASSERT_FALSE(rows.empty());
  const double last = rows.back().t;
  int at_end = 0;
  for (const Row& row : rows) {
    if (row.t != last) continue;
    ++at_end;
    EXPECT_EQ(row.mode, "done") << "UAV " << row.id;
    const bool in_slab = std::abs(row.x - 6.0) < 0.05 + 0.1 && std::abs(row.y) < 1.5 && row.z < 2.2;
    EXPECT_FALSE(in_slab) << "UAV " << row.id << " at (" << row.x << ", " << row.y << ", " << row.z << ")";
  }
  EXPECT_EQ(at_end, 40);
}

fs::path TestFlight(const std::string& name) {
  return fs::path(TRIFLOCK_SOURCE_DIR) / "tests" / "data" / "flights" / (name + ".yaml");
}

// Flies `scenario` with the paper's memoryless rules (planner.memory_kib 0)
// into a fresh folder; expects the mission to fail (exit 1). Returns its metrics.
nlohmann::json FlyMemoryless(const fs::path& scenario) {
  const fs::path without = FreshDir(scenario.stem().string() + "-memoryless");
  const Result r0 = RunCli("run " + scenario.string() + " -o " + without.string() +
                           " --quiet --set planner.memory_kib=0");
  EXPECT_EQ(r0.exit_code, 1) << scenario;
  return ReadJson(without / "metrics.json");
}

// Flies tests/data/flights/NAME.yaml into a fresh folder; expects success with
// every UAV at its goal and no collision. Returns the folder.
fs::path FlyTestFlight(const std::string& name, int uavs) {
  const fs::path scenario = TestFlight(name);
  const fs::path dir = FreshDir(name);
  const Result r = RunCli("run " + scenario.string() + " -o " + dir.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.stderr_text;
  const auto m = ReadJson(dir / "metrics.json");
  EXPECT_TRUE(m["success"].get<bool>()) << name;
  EXPECT_EQ(m["goals_reached"].get<int>(), uavs) << name;
  EXPECT_EQ(m["collisions"]["uav_obstacle"].get<int>(), 0) << name;
  EXPECT_EQ(m["collisions"]["uav_uav"].get<int>(), 0) << name;
  return dir;
}

// Waypoints, individual goals, assembly from scattered starts and a long wall
// with one open end: after the team goal the relay UAV 1 meets the wall on its
// way back to its held slot and follows it toward the closed end; eight
// spacings on it turns and goes the other way (before that rule it followed
// the wall and the arena's faces all the way round, to x = -4.7).
TEST(Scenarios, DissolvedRelayTurnsBackFromALongWall) {
  const fs::path dir = FlyTestFlight("long-wall-relay", 9);
  const auto m = ReadJson(dir / "metrics.json");
  const double team_goal = m["time_to_goal_s"].get<double>();
  double min_x = 1e9;
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 1 && row.t > team_goal) min_x = std::min(min_x, row.x);
  }
  EXPECT_GT(min_x, 5.0);  // never back round the arena behind the box at x 4..6
}

// Planning memory's trail (docs/algorithm.md §12): in each of these flights
// followers met an obstacle the leader had already gone round or over; with
// the paper's memoryless rules some of them never find the way (the mission
// fails), with the default planning memory they retrace the leader's trail.
// memoryless_reached: how many reach their goals with the memoryless rules (-1: not checked, the
// flight shows the trail only)
void ExpectTheTrailBringsEveryoneThrough(const fs::path& scenario, int uavs, int memoryless_reached) {
  const fs::path with = FreshDir(scenario.stem().string() + "-trail");
  const Result r = RunCli("run " + scenario.string() + " -o " + with.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto m = ReadJson(with / "metrics.json");
  EXPECT_EQ(m["goals_reached"].get<int>(), uavs);
  EXPECT_EQ(m["collisions"]["uav_uav"].get<int>(), 0);
  EXPECT_EQ(m["collisions"]["uav_obstacle"].get<int>(), 0);
  if (memoryless_reached < 0) return;
  EXPECT_EQ(FlyMemoryless(scenario)["goals_reached"].get<int>(), memoryless_reached);
}

TEST(Scenarios, DoubleCupFollowersRetraceTheLeadersTrail) {
  ExpectTheTrailBringsEveryoneThrough(Scenario("double-cup"), 5, 2);
}

TEST(Scenarios, PartitionThenSlabFollowerRetracesTheLeadersTrail) {
  ExpectTheTrailBringsEveryoneThrough(TestFlight("partition-then-slab"), 3, -1);
}

// Planning memory's layer search (docs/algorithm.md §12): a slab hanging across
// the whole arena. The leader meets both side faces at its altitude, tries the
// lowest altitude and passes under; the memoryless rules never find the way.
TEST(Scenarios, HangingSlabIsPassedUnderWithPlanningMemory) {
  const fs::path scenario = TestFlight("hanging-slab");
  const fs::path dir = FlyTestFlight("hanging-slab", 3);
  double lowest_under = 1e9;  // the leader's altitude under the slab (x 4 .. 4.6)
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 0 && row.x > 4.0 && row.x < 4.6) lowest_under = std::min(lowest_under, row.z);
  }
  EXPECT_LT(lowest_under, 1.0 - 0.1);  // under the slab with the UAV's radius to spare
  EXPECT_EQ(FlyMemoryless(scenario)["goals_reached"].get<int>(), 0);
}

// Reflex memory (docs/algorithm.md §12): a table leg across a cube diagonal of
// a follower's cones is seen only when the in-flight reflex turns a move back
// at the touch. A move turned back twice at one place stays blocked there, so
// the leg is touched at most twice (remembering the direction alone, the
// follower touched it 316 times), and every UAV still reaches its goal.
TEST(Scenarios, AThinLegIsNotTouchedAgainFromTheSamePlace) {
  const fs::path scenario = TestFlight("table-legs-15");
  const fs::path dir = FreshDir("table-legs-15");
  RunCli("run " + scenario.string() + " -o " + dir.string() + " --quiet");
  const auto m = ReadJson(dir / "metrics.json");
  EXPECT_LE(m["collisions"]["uav_obstacle"].get<int>(), 2);
  EXPECT_EQ(m["collisions"]["uav_uav"].get<int>(), 0);
  EXPECT_EQ(m["goals_reached"].get<int>(), 15);
  EXPECT_FALSE(m["completion_time_s"].is_null());
}

// The planning map's probe (docs/algorithm.md §12, "Search"): a slab hanging
// across the whole arena is passed under where the leader meets it, instead of
// its face being tried cell by cell, row by row, past max_time.
TEST(Scenarios, AWideHangingSlabIsProbedOverAndUnderWhereTheLeaderMeetsIt) {
  const fs::path dir = FlyTestFlight("hanging-slab-wide-5", 5);
  const auto m = ReadJson(dir / "metrics.json");
  ASSERT_FALSE(m["time_to_goal_s"].is_null());
  EXPECT_LT(m["time_to_goal_s"].get<double>(), 180.0);  // of max_time 220
  double lowest_under = 1e9;  // the leader's altitude under the slab (x 4.69 .. 4.81, down to 1.1)
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 0 && row.x > 4.6 && row.x < 4.9) lowest_under = std::min(lowest_under, row.z);
  }
  EXPECT_LT(lowest_under, 1.1 - 0.1);
}

// The UAVs that follow someone and whose planning map the report lists.
std::set<int> FollowersWithMaps(const fs::path& dir) {
  std::ifstream in(dir / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string open = "id=\"triflock-data\">";
  const auto from = html.find(open);
  EXPECT_NE(from, std::string::npos);
  if (from == std::string::npos) return {};
  const auto to = html.find("</script>", from);
  const auto data = nlohmann::json::parse(html.substr(from + open.size(), to - from - open.size()));
  std::set<int> followers;
  for (const auto& map : data["memory"]) {
    const int uav = map["uav"].get<int>();
    if (data["uavs"][uav]["leader"].get<int>() >= 0) followers.insert(uav);  // follows someone
  }
  return followers;
}

// Two followers whose held slots lie behind a zigzag of walls reach them with
// planning memory (docs/algorithm.md §12, "Dissolved followers"; memoryless,
// only two UAVs reach their goals).
TEST(Scenarios, DissolvedFollowersBehindAZigzagReachTheirSlots) {
  FlyTestFlight("zigzag-dissolve-15", 15);
  EXPECT_EQ(FlyMemoryless(TestFlight("zigzag-dissolve-15"))["goals_reached"].get<int>(), 2);  // the paper's rules
}

// After the dissolve (docs/algorithm.md §5, "Mission end"), with planning
// memory, a follower far from the slot it holds boosts there as it did to its
// moving slot: in late-followers-15 six UAVs are 20 m behind when the team
// goal is reached at 168 s; they boost on, and all fifteen are at their goals
// by 280 s of 310 (at cruise speed one was still on its way at 310 s).
TEST(Scenarios, DissolvedFollowersBoostToTheSlotsTheyHold) {
  const fs::path dir = FlyTestFlight("late-followers-15", 15);
  EXPECT_LT(ReadJson(dir / "metrics.json")["completion_time_s"].get<double>(), 280.0);
}

// Dissolved followers plan with a map of their own (docs/algorithm.md §12):
// after the team goal, UAVs whose held slots lie behind walls stall there and
// map as a leader does; the report lists their maps. (settle-x-5's followers
// did too until a blocked move was recorded as a reading: they now get there
// without one.)
TEST(Scenarios, DissolvedFollowersPlanWithAMapOfTheirOwn) {
  EXPECT_FALSE(FollowersWithMaps(FlyTestFlight("long-wall-relay", 9)).empty());
}

// Settling x (docs/algorithm.md §3): a UAV whose YZ search toward its
// individual goal began while another UAV stood in its way along x settles x
// once the way clears, instead of hovering a step from its goal until max_time:
// UAV 1 reaches its goal within a minute of the team goal (16 s after it).
TEST(Scenarios, AFixedGoalIsSettledOnceTheUavInTheWayMovesOn) {
  const fs::path dir = FlyTestFlight("settle-x-5", 5);
  const double team_goal = ReadJson(dir / "metrics.json")["time_to_goal_s"].get<double>();
  double reached = -1;
  std::ifstream events(dir / "events.jsonl");
  for (std::string line; std::getline(events, line);) {
    const auto e = nlohmann::json::parse(line);
    if (e["type"] == "goal_reached" && e["uav"] == 1) reached = e["t"].get<double>();
  }
  ASSERT_GE(reached, 0.0);
  EXPECT_LT(reached - team_goal, 60.0);
}

// Beacons (docs/algorithm.md §12): a hundred UAVs in one formation through
// boxes. Without beacons followers crossing in the blind spots between the
// cones touch; with them nobody does, every UAV reaches its goal, the beacons
// are counted with the messages, and the flight is the same at any thread count.
TEST(Scenarios, BeaconsKeepACrowdedFormationFromTouching) {
  const fs::path scenario = TestFlight("crowded-boxes-100");
  const fs::path without = FreshDir("crowded-no-beacons");
  RunCli("run " + scenario.string() + " -o " + without.string() + " --quiet");
  const auto m0 = ReadJson(without / "metrics.json");
  EXPECT_GT(m0["collisions"]["uav_uav"].get<int>(), 0);
  std::string trajectory[2];
  for (int threads : {1, 3}) {
    const fs::path dir = FreshDir("crowded-beacons-" + std::to_string(threads));
    const Result r = RunCli("run " + scenario.string() + " -o " + dir.string() + " --quiet --threads " +
                            std::to_string(threads) + " --set comms.beacon_hz=10");
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    const auto m = ReadJson(dir / "metrics.json");
    EXPECT_EQ(m["collisions"]["uav_uav"].get<int>(), 0);
    EXPECT_EQ(m["collisions"]["uav_obstacle"].get<int>(), 0);
    EXPECT_EQ(m["goals_reached"].get<int>(), 100);
    // 100 UAVs beacon ten times a second: far more messages, each of 29 bytes
    const double seconds = m["sim_time_s"].get<double>();
    EXPECT_GE(m["messages"]["sent"].get<double>(), m0["messages"]["sent"].get<double>() * 0.5 + 0.9 * 1000 * seconds);
    EXPECT_GT(m["messages"]["bytes"].get<double>(), 24.0 * m["messages"]["sent"].get<double>());
    std::ifstream in(dir / "trajectory.csv", std::ios::binary);
    trajectory[threads == 1 ? 0 : 1].assign(std::istreambuf_iterator<char>(in), {});
  }
  EXPECT_FALSE(trajectory[0].empty());
  EXPECT_TRUE(trajectory[0] == trajectory[1]) << "beacons made the flight depend on the thread count";
}

// Two ceilings across a vertical shaft, their openings offset in x from the
// goal straight above: the YZ search (x held) circles below the first one until
// it falls back to an XZ search, which finds each opening.
TEST(Scenarios, CeilingOpeningOffsetInXIsFoundByTheXzFallback) {
  const fs::path dir = FlyTestFlight("ceiling-shaft", 5);
  bool leader_out_of_plane = false;  // the leader left x = 0 to go round a ceiling's edge
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 0 && std::abs(row.x) > 1.0) leader_out_of_plane = true;
  }
  EXPECT_TRUE(leader_out_of_plane);
}

// Planning map (docs/algorithm.md §12): a goal sealed in a box. The leader's
// map records the faces, a search over the whole arena finds no way twice,
// the UAV hovers and reports goal_unreachable; the run ends at once, exit 1,
// and the summary line names the UAV. The paper's rules circle until max_time.
TEST(Scenarios, SealedGoalIsReportedUnreachableLongBeforeMaxTime) {
  const fs::path dir = FreshDir("sealed-goal");
  const Result r = RunCli("run " + Scenario("sealed-goal").string() + " -o " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("goal unreachable for UAV 0"), std::string::npos) << r.stderr_text;
  const auto m = ReadJson(dir / "metrics.json");
  EXPECT_FALSE(m["success"].get<bool>());
  EXPECT_EQ(m["unreachable"], nlohmann::json::array({0}));
  EXPECT_LT(m["sim_time_s"].get<double>(), 300.0);  // max_time is 600 s
  EXPECT_EQ(m["collisions"]["uav_obstacle"].get<int>(), 0);
  EXPECT_NE(ReadText(dir / "events.jsonl").find(R"("type":"goal_unreachable","uav":0)"), std::string::npos);

  // a team: the followers of an unreachable leader are stranded, the run ends too
  const fs::path team = FreshDir("sealed-goal-team");
  const Result t = RunCli("run " + Scenario("sealed-goal").string() + " -o " + team.string() +
                          " --quiet --set swarm.count=5");
  EXPECT_EQ(t.exit_code, 1);
  const auto mt = ReadJson(team / "metrics.json");
  EXPECT_EQ(mt["unreachable"], nlohmann::json::array({0}));
  EXPECT_LT(mt["sim_time_s"].get<double>(), 300.0);

  // memoryless: no map, nothing is proved, the run lasts until max_time
  const auto m0 = FlyMemoryless(Scenario("sealed-goal"));
  EXPECT_FALSE(m0.contains("unreachable"));
  EXPECT_DOUBLE_EQ(m0["sim_time_s"].get<double>(), 600.0);
}

// Planning map (docs/algorithm.md §12): the way on is up through one of a
// ceiling's openings, behind the wall that closes its lower level. The
// paper's rules follow that wall until max_time; the map's second tier (over
// or under what was seen) explores the ceiling and finds an opening.
TEST(Scenarios, CeilingOpeningsAreFoundByThePlanningMap) {
  ExpectAccomplished("ceiling-openings", 3);
  double max_z = 0;
  for (const Row& row : ReadTrajectory(Flown("ceiling-openings") / "trajectory.csv")) {
    if (row.id == 0) max_z = std::max(max_z, row.z);
  }
  EXPECT_GT(max_z, 1.95);  // above the ceiling's top
  EXPECT_TRUE(FlyMemoryless(Scenario("ceiling-openings"))["time_to_goal_s"].is_null());
}

// Planning map, under a plate (docs/algorithm.md §12): a low ceiling whose
// openings lie in a strip away from the wall that closes its lower level. The
// map takes over as soon as the leader is under the plate with the way ahead
// blocked and sweeps at the altitude that sees the plate: the leader climbs
// through the strip and all five reach their goals within max_time (waiting
// for the stall counts, the leader never did); memoryless, none.
TEST(Scenarios, UnderAPlateTheMapSweepsWhereItSeesThePlate) {
  const fs::path scenario = TestFlight("low-plate-5");
  const fs::path dir = FlyTestFlight("low-plate-5", 5);
  bool through_the_strip = false;  // above the plate's top (1.62 m) over the strip of openings
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 0 && row.x > 5.6 && row.x < 7.5 && row.z > 1.62 + 0.1) through_the_strip = true;
  }
  EXPECT_TRUE(through_the_strip);
  EXPECT_EQ(FlyMemoryless(scenario)["goals_reached"].get<int>(), 0);
}

// Flies a test flight and expects its leader under the plate of a ceiling (x
// in (x0, x1), below z) before `under_by` s, and everyone done before `done_by`.
void ExpectUnderThePlateBy(const std::string& name, double x0, double x1, double z, double under_by,
                           double done_by) {
  const fs::path dir = FlyTestFlight(name, 3);
  double under = -1;
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 0 && row.x > x0 && row.x < x1 && row.z < z) {
      under = row.t;
      break;
    }
  }
  EXPECT_GT(under, 0.0) << name;
  EXPECT_LT(under, under_by) << name;
  EXPECT_LT(ReadJson(dir / "metrics.json")["completion_time_s"].get<double>(), done_by) << name;
}

// The vertical probe (docs/algorithm.md §12): blocked by a ceiling's edge and
// the wall over it, with its goal lower, the leader probes down toward the
// goal's altitude and flies in under the plate (underside 1.7 m) by 70 s
// (55 s; it climbed to the arena's top and swept the wall up there before:
// 96 s), everyone at the goals by 160 s of 210 (131; 203 before).
TEST(Scenarios, AStalledLeaderProbesTowardTheGoalsAltitude) {
  ExpectUnderThePlateBy("entry-wall-3", 3.6, 8.2, 1.7, 70.0, 160.0);
}

// ... and climbs first where the goal is not lower: at the second ceiling's
// wall the climb meets the arena's top, the probe goes the other way, down
// past the plate (underside 2.0 m), and the leader is under it by 100 s (87;
// 130 when it swept the wall at the top), everyone at the goals by 160 s of
// 250 (133; 197 before).
TEST(Scenarios, AProbeThatMeetsTheArenasTopGoesTheOtherWay) {
  ExpectUnderThePlateBy("entry-wall-climbed-3", 11.2, 18.0, 2.0, 100.0, 160.0);
}

// An opening overhead (docs/algorithm.md §12): flying under a plate it sees,
// the leader passes under an opening in the plate with its goal higher and
// climbs through it at once, over the plate (top 1.99 m) above the strip of
// openings within 25 s and everyone at the goals within 60 s of 200 (flying
// on to the far wall, its map swept the plate: over it at 79 s, all at 105 s).
TEST(Scenarios, AnOpeningOverheadIsTakenWhenTheGoalIsHigher) {
  const fs::path dir = FlyTestFlight("opening-overhead-3", 3);
  double over = -1;  // when the leader first rose above the plate over the strip
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 0 && row.x > 7.9 && row.x < 9.7 && row.z > 1.99 + 0.1) {
      over = row.t;
      break;
    }
  }
  EXPECT_GT(over, 0.0);
  EXPECT_LT(over, 25.0);
  EXPECT_LT(ReadJson(dir / "metrics.json")["completion_time_s"].get<double>(), 60.0);
}

// A ceiling 0.8 m over the leader's cruise altitude, out of its upward
// sensor's reach, and a wall closing its lower level (docs/algorithm.md §12,
// "Climbing first"): stalled at that wall with nothing overhead, the leader
// climbs before its map sweeps the wall, sees the plate within 40 s and
// reaches the goal by 120 s of 170 (sweeping the wall at its altitude first it
// climbed at 77 s and arrived at 153 s, and a follower never did).
TEST(Scenarios, StalledWithNothingOverheadTheLeaderClimbsFirst) {
  const fs::path dir = FlyTestFlight("high-plate-3", 3);
  double climbed = -1;  // when the leader first rose to 1.35 m at the far wall (x 7.6)
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 0 && row.x > 7.0 && row.z > 1.35) {
      climbed = row.t;
      break;
    }
  }
  EXPECT_GT(climbed, 0.0);
  EXPECT_LT(climbed, 40.0);
  EXPECT_LT(ReadJson(dir / "metrics.json")["time_to_goal_s"].get<double>(), 120.0);
}

// A ceiling 0.3 m over the leader's cruise altitude whose lower level a wall
// closes at its far end (docs/algorithm.md §12, "Under a plate"): boxed at that
// wall, the map presumes it across the plate's width and sweeps the plate for
// its openings, not the wall for a gap. The leader follows the far wall over
// less than half the arena's 14 m width, and all three are at their goals by
// 90 s of 170 (sweeping the wall across the whole width first: 13 m along it,
// all at their goals at 112 s).
TEST(Scenarios, UnderAPlateTheWallAheadIsPresumedAcrossItsWidth) {
  const fs::path dir = FlyTestFlight("far-wall-3", 3);
  double lo = 1e9, hi = -1e9;  // the leader's y beside the far wall (x 8.7), under the plate (1.8 m)
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 0 && row.x > 8.0 && row.z < 1.8) {
      lo = std::min(lo, row.y);
      hi = std::max(hi, row.y);
    }
  }
  EXPECT_LT(hi - lo, 7.0);
  EXPECT_LT(ReadJson(dir / "metrics.json")["completion_time_s"].get<double>(), 90.0);
}

// After the dissolve a follower still under the plate meets its far wall on
// its own: the map takes over at once there too, presumes the wall across the
// plate's width and finds a way up. UAV 2 spends under 50 s beside the far
// wall (x 10.4) and all three are at their goals by 170 s of 200 (sweeping the
// wall instead: 76 s beside it to the end of the flight, never at its goal).
TEST(Scenarios, AfterTheDissolveTheWallAheadUnderAPlateIsPresumedToo) {
  const fs::path dir = FlyTestFlight("dissolved-under-plate-3", 3);
  int beside = 0;  // UAV 2's ticks beside the far wall, under the plate (2.1 m)
  for (const Row& row : ReadTrajectory(dir / "trajectory.csv")) {
    if (row.id == 2 && row.x > 9.6 && row.z < 2.1) ++beside;
  }
  EXPECT_LT(beside * 0.02, 50.0);
  EXPECT_LT(ReadJson(dir / "metrics.json")["completion_time_s"].get<double>(), 170.0);
}

// The map's climb first is not asked for when a neighbour's beacon blocks it:
// asked for at every decision and turned back every time, a UAV among
// neighbours settled at their slots hovered to the end of the flight.
TEST(Scenarios, TheClimbBeforeTheMapIsNotAskedForIntoANeighboursWay) {
  const fs::path dir = FlyTestFlight("settled-neighbours-100", 100);
  EXPECT_NE(ReadText(dir / "events.jsonl").find(R"("type":"goal_reached","uav":93,)"), std::string::npos);
}

// A follower left more than the radio's range behind the leader it follows
// deems it failed and re-attaches, to leaders it never hears (docs/algorithm.md
// §6): it goes on to the slot it had, comes back into range and hears the
// dissolve. Before, it hovered where the link was lost (4 of 5 at their goals).
TEST(Scenarios, AFollowerOutOfRangeGoesOnToTheSlotItHad) {
  const fs::path dir = FlyTestFlight("out-of-range-5", 5);
  const auto m = ReadJson(dir / "metrics.json");
  EXPECT_EQ(m["faults"]["uav_failures"].get<int>(), 0);
  EXPECT_GE(m["faults"]["repairs"].get<int>(), 1);  // the link lost: out of range, not failed
}

TEST(Scenarios, PartitionMediumPassesOver) {
  ExpectAccomplished("partition-medium", 5);
  const auto rows = ReadTrajectory(Flown("partition-medium") / "trajectory.csv");
  EXPECT_TRUE(ModesOf(rows, 0).count("avoid_medium"));
  double max_z = 0;
  for (const Row& r : rows) {
    if (r.id == 0) max_z = std::max(max_z, r.z);
  }
  EXPECT_GT(max_z, 1.8);  // above the partition's top
}

TEST(Scenarios, BoxHardBacksOut) {
  ExpectAccomplished("box-hard", 5);
  const auto rows = ReadTrajectory(Flown("box-hard") / "trajectory.csv");
  EXPECT_TRUE(ModesOf(rows, 0).count("avoid_hard"));
}

TEST(Scenarios, NarrowPassageLayersAndFlowRate) {
  ExpectAccomplished("narrow-passage", 5);
  const auto rows = ReadTrajectory(Flown("narrow-passage") / "trajectory.csv");
  bool layered = false;
  for (const Row& r : rows) layered = layered || r.mode == "layered";
  EXPECT_TRUE(layered);
  const auto m = ReadJson(Flown("narrow-passage") / "metrics.json");
  EXPECT_GE(m["passage"]["uavs"].get<int>(), 2);
  EXPECT_GT(m["passage"]["flow_uavs_per_s"].get<double>(), 0.0);
}

TEST(Scenarios, Forest15) { ExpectAccomplished("forest-15", 15); }

TEST(Scenarios, Lattice63) { ExpectAccomplished("lattice-63", 63); }

TEST(Determinism, SameScenarioSameBytes) {
  const fs::path a = FreshDir("det-a");
  const fs::path b = FreshDir("det-b");
  ASSERT_EQ(RunCli("run " + Scenario("forest-15").string() + " -o " + a.string() + " -q").exit_code, 0);
  ASSERT_EQ(RunCli("run " + Scenario("forest-15").string() + " -o " + b.string() + " -q --threads 2").exit_code, 0);
  for (const char* f : {"trajectory.csv", "events.jsonl", "timeseries.csv", "scenario.resolved.yaml"}) {
    EXPECT_EQ(ReadText(a / f), ReadText(b / f)) << f;
  }
  auto ma = ReadJson(a / "metrics.json");
  auto mb = ReadJson(b / "metrics.json");
  ma.erase("wall_time_s");
  mb.erase("wall_time_s");
  EXPECT_EQ(ma, mb);
}

TEST(Determinism, ResolvedScenarioReproducesTheRun) {
  const fs::path& first = Flown("paper-five-uavs");
  const fs::path again = FreshDir("resolved-again");
  ASSERT_EQ(RunCli("run " + (first / "scenario.resolved.yaml").string() + " -o " + again.string() + " -q").exit_code, 0);
  EXPECT_EQ(ReadText(first / "trajectory.csv"), ReadText(again / "trajectory.csv"));
}

TEST(Cli, MissionFailedExitsOne) {
  const fs::path dir = FreshDir("too-short");
  const Result r = RunCli("run " + Scenario("wall-easy").string() + " -o " + dir.string() + " -q --set sim.max_time=5");
  EXPECT_EQ(r.exit_code, 1);
  const auto m = ReadJson(dir / "metrics.json");
  EXPECT_FALSE(m["success"].get<bool>());
  EXPECT_TRUE(m["time_to_goal_s"].is_null());
}

TEST(Cli, BadScenarioExitsTwoWithLocationAndWritesNothing) {
  const fs::path dir = FreshDir("bad");
  const fs::path bad = fs::temp_directory_path() / ("triflock-e2e-bad-" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(bad);
    out << "format: triflock/1\narena: { min: [0, 0, 0], max: [10, 4, 3] }\nswarm:\n  count: 5\n  spacing: 0.4\n"
           "mission: { goal: [8, 2, 1.2] }\n";
  }
  const Result r = RunCli("run " + bad.string() + " -o " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find(bad.filename().string() + ":5:"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("swarm.spacing"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "metrics.json"));
  const Result v = RunCli("validate " + bad.string());
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_EQ(RunCli("validate " + Scenario("paper-five-uavs").string()).exit_code, 0);
  EXPECT_EQ(RunCli("run").exit_code, 2);            // usage
  EXPECT_EQ(RunCli("frobnicate x").exit_code, 2);  // usage
}

TEST(Cli, SeedAndSetOverridesAreApplied) {
  const fs::path dir = FreshDir("overrides");
  ASSERT_EQ(RunCli("run " + Scenario("free-space").string() + " -o " + dir.string() +
                   " -q --seed 42 --set swarm.count=3 --set name=renamed")
                .exit_code,
            0);
  const std::string resolved = ReadText(dir / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("seed: 42"), std::string::npos);
  EXPECT_NE(resolved.find("count: 3"), std::string::npos);
  EXPECT_NE(resolved.find("renamed"), std::string::npos);
  EXPECT_EQ(ReadJson(dir / "metrics.json")["uav_count"].get<int>(), 3);
}

}  // namespace

namespace {

nlohmann::json FaultMetrics(const std::string& name) {
  const auto m = ReadJson(Flown(name) / "metrics.json");
  EXPECT_TRUE(m["success"].get<bool>()) << name;
  EXPECT_EQ(m["collisions"]["uav_obstacle"].get<int>(), 0) << name;
  EXPECT_EQ(m["collisions"]["uav_uav"].get<int>(), 0) << name;
  return m;
}

std::vector<nlohmann::json> Events(const std::string& name) {
  std::ifstream in(Flown(name) / "events.jsonl");
  std::vector<nlohmann::json> events;
  std::string line;
  while (std::getline(in, line)) events.push_back(nlohmann::json::parse(line));
  return events;
}

TEST(Faults, LossyRadioStillAccomplished) {
  const auto m = FaultMetrics("lossy-radio");
  // about 30% of receptions are lost: every transmission has one or two receivers
  const double sent = m["messages"]["sent"].get<double>();
  const double delivered = m["messages"]["delivered"].get<double>();
  EXPECT_LT(delivered, 2.0 * sent * 0.85);
  EXPECT_GT(delivered, sent * 0.5);
}

TEST(Faults, NoisySensorsStillAccomplished) {
  const auto m = FaultMetrics("noisy-sensors");
  EXPECT_GT(m["faults"]["readings_dropped"].get<int>(), 0);
}

TEST(Faults, FollowerFailureIsRepaired) {
  const auto m = FaultMetrics("follower-failure");
  EXPECT_EQ(m["faults"]["uav_failures"].get<int>(), 1);
  EXPECT_EQ(m["goals_reached"].get<int>(), 4);  // every survivor
  EXPECT_GE(m["faults"]["repairs"].get<int>(), 2);
  // UAV 1's followers (3 and 4) re-attach to UAV 0, and UAV 1 ends on the floor
  std::set<int> repaired;
  for (const auto& e : Events("follower-failure")) {
    if (e["type"] == "repair") repaired.insert(e["uav"].get<int>());
  }
  EXPECT_EQ(repaired, (std::set<int>{3, 4}));
  const auto rows = ReadTrajectory(Flown("follower-failure") / "trajectory.csv");
  const Row* last1 = nullptr;
  for (const Row& r : rows) {
    if (r.id == 1) last1 = &r;
  }
  ASSERT_NE(last1, nullptr);
  EXPECT_EQ(last1->mode, "failed");
  EXPECT_NEAR(last1->z, 0.1, 1e-6);  // resting on the floor (radius above it)
}

TEST(Faults, LeaderFailurePromotesAFollower) {
  const auto m = FaultMetrics("leader-failure");
  EXPECT_EQ(m["faults"]["uav_failures"].get<int>(), 1);
  EXPECT_FALSE(m["time_to_goal_s"].is_null());
  int team_goal_by = -1;
  for (const auto& e : Events("leader-failure")) {
    if (e["type"] == "team_goal") team_goal_by = e["uav"].get<int>();
  }
  EXPECT_EQ(team_goal_by, 1);  // UAV 1 was promoted and reached the team goal
}

TEST(Faults, SameSeedSameBytesOtherSeedOtherBytes) {
  const fs::path a = FreshDir("faults-a");
  const fs::path b = FreshDir("faults-b");
  const fs::path c = FreshDir("faults-c");
  const std::string scenario = Scenario("noisy-sensors").string();
  ASSERT_EQ(RunCli("run " + scenario + " -o " + a.string() + " -q --set comms.loss=0.2").exit_code, 0);
  ASSERT_EQ(RunCli("run " + scenario + " -o " + b.string() + " -q --set comms.loss=0.2").exit_code, 0);
  RunCli("run " + scenario + " -o " + c.string() + " -q --set comms.loss=0.2 --seed 77");
  EXPECT_EQ(ReadText(a / "trajectory.csv"), ReadText(b / "trajectory.csv"));
  EXPECT_NE(ReadText(a / "trajectory.csv"), ReadText(c / "trajectory.csv"));
}

// The baselines (docs/baselines.md) write the same run folder, report and swarm metrics included.
TEST(Baselines, RunWritesEveryOutputWithTheSwarmMetrics) {
  for (const char* algorithm : {"reynolds", "olfati-saber", "vasarhelyi"}) {
    SCOPED_TRACE(algorithm);
    const fs::path dir = FreshDir(std::string("baseline-") + algorithm);
    const Result r = RunCli("run " + Scenario("free-space").string() + " -o " + dir.string() +
                            " --quiet --set swarm.algorithm=" + algorithm);
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    for (const char* file : {"metrics.json", "trajectory.csv", "events.jsonl", "scenario.resolved.yaml",
                             "report.html", "timeseries.csv"}) {
      EXPECT_TRUE(fs::exists(dir / file)) << file;
    }
    const nlohmann::json m = ReadJson(dir / "metrics.json");
    EXPECT_TRUE(m.at("success").get<bool>());
    EXPECT_GT(m.at("messages").at("sent").get<double>(), 0);
    for (const char* key : {"safety", "order", "union", "connectivity", "obstacle_safety", "phi_vel", "phi_corr",
                            "phi_coll", "phi_wall", "phi_disc", "phi_cluster", "fitness"}) {
      EXPECT_TRUE(m.at("swarm").contains(key)) << key;
    }
    const std::string resolved = ReadText(dir / "scenario.resolved.yaml");
    EXPECT_NE(resolved.find(std::string("algorithm: ") + algorithm), std::string::npos);
    EXPECT_NE(resolved.find(std::string("  ") + algorithm + ":\n"), std::string::npos) << resolved;
    // nobody follows anybody, and the modes are the ones docs/baselines.md names
    std::istringstream trajectory(ReadText(dir / "trajectory.csv"));
    std::string line;
    std::getline(trajectory, line);
    std::set<std::string> modes;
    bool leaderless = true;
    while (std::getline(trajectory, line)) {
      const std::size_t mode_at = line.find(',', line.find(',', line.find(',', line.find(',', line.find(',') + 1) + 1) + 1) + 1);
      const std::size_t leader_at = line.find(',', mode_at + 1);
      modes.insert(line.substr(mode_at + 1, leader_at - mode_at - 1));
      leaderless = leaderless && line.substr(leader_at + 1) == "-1";
    }
    EXPECT_TRUE(leaderless);
    for (const std::string& mode : modes) {
      EXPECT_TRUE(mode == "cruise" || mode == "avoid_easy" || mode == "done" || mode == "wait") << mode;
    }
    EXPECT_TRUE(modes.count("done"));
  }
  // a trace records EPBHA's ticks: a baseline refuses it (bad usage)
  const fs::path dir = FreshDir("baseline-trace");
  const Result r = RunCli("run " + Scenario("free-space").string() + " -o " + dir.string() + " --trace " +
                          (dir.parent_path() / "t.trace").string() + " --quiet --set swarm.algorithm=reynolds");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("--trace"), std::string::npos) << r.stderr_text;
}

}  // namespace
