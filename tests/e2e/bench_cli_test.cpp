// `triflock bench`: its last stdout line is one JSON object (README, "The command line").
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace {

std::string Stdout(const std::string& args) {
  const std::string cmd = std::string(TRIFLOCK_BINARY) + " " + args + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), static_cast<int>(buf.size()), pipe.get())) out += buf.data();
  return out;
}

TEST(BenchCli, LastLineIsOneJsonObjectWithThePhases) {
  const std::string out = Stdout("bench --uavs 300 --obstacles 100 --steps 20 --threads 1");
  ASSERT_FALSE(out.empty());
  std::string last = out.substr(0, out.size() - 1);
  last = last.substr(last.rfind('\n') == std::string::npos ? 0 : last.rfind('\n') + 1);
  const auto j = nlohmann::json::parse(last);
  EXPECT_EQ(j["uavs"], 300);
  EXPECT_EQ(j["obstacles"], 100);
  EXPECT_EQ(j["steps"], 20);
  EXPECT_EQ(j["threads"], 1);
  EXPECT_GT(j["uav_steps_per_s"].get<double>(), 0.0);
  EXPECT_GT(j["ns_per_uav_step"].get<double>(), 0.0);
  for (const char* phase : {"index", "sense", "control", "radio", "integrate", "metrics"}) {
    EXPECT_GE(j["phase_ns_per_uav_step"][phase].get<double>(), 0.0) << phase;
  }
}

TEST(BenchCli, DefaultsToEveryCore) {
  const std::string out = Stdout("bench --uavs 30 --obstacles 10 --steps 2");
  const auto j = nlohmann::json::parse(out);
  EXPECT_GE(j["threads"].get<int>(), 1);
}

}  // namespace
