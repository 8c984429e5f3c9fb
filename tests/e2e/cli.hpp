// What the command-line tests of `triflock worlds`, `sweep` and `compare`
// share: running the binary to its end, splitting its text outputs, and a
// folder of generated worlds made once per test process.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace triflock::test {

// The lines of a text.
inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The comma-separated fields of a csv line (a trailing comma: an empty last field).
inline std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Runs `triflock args...` (its stdout and stderr in prefix.stdout, prefix.stderr) to its end: the exit status.
inline int Triflock(const std::vector<std::string>& args, const fs::path& prefix) {
  Child child(args, prefix);
  EXPECT_TRUE(child.Wait(std::chrono::seconds(300)));
  return child.exit_code();
}

// `count` tiny worlds of 3 UAVs (`triflock worlds --seed 2`) in the scratch folder `name`.
inline fs::path GeneratedWorlds(const std::string& name, int count) {
  const fs::path d = ScratchDir(name);
  EXPECT_EQ(Triflock({"worlds", "--count", std::to_string(count), "--seed", "2", "--uavs", "3", "-o", d.string()},
                     d / "log"),
            0);
  fs::remove(d / "log.stdout");
  fs::remove(d / "log.stderr");
  return d;
}

}  // namespace triflock::test
