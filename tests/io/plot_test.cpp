#include "triflock/io/plot.hpp"

#include "triflock/io/output_error.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace triflock::io {
namespace {

namespace fs = std::filesystem;

struct RunFolder {
  fs::path dir;
  explicit RunFolder(int uavs = 5) {
    std::string pattern = (fs::temp_directory_path() / "triflock-plot-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp");
    dir = pattern;
    std::ofstream traj(dir / "trajectory.csv");
    traj << "t,id,x,y,z,mode,leader\n";
    std::ofstream series(dir / "timeseries.csv");
    series << "t,min_separation_m,formation_error_rms_m,formation_error_max_m,messages_sent\n";
    for (int k = 0; k <= 200; ++k) {
      const double t = k * 0.05;
      for (int i = 0; i < uavs; ++i) {
        traj << fmt::format("{:.2f},{},{:.3f},{:.3f},{:.3f},cruise,{}\n", t, i, 0.5 * t - i * 0.8,
                            (i % 2 ? 0.5 : -0.5) * i, 1.2 + 0.1 * std::sin(t), i == 0 ? -1 : (i - 1) / 2);
      }
      // the first samples have no separation: the field stays empty
      series << fmt::format("{:.2f},{},{:.3f},{:.3f},{}\n", t, k < 3 ? "" : "0.9", 0.05, 0.1, k * 4);
    }
    std::ofstream(dir / "scenario.resolved.yaml")
        << "format: triflock/1\nname: \"it's <b>a</b> {test}\"\n"
           "arena: { min: [-4, -4, 0], max: [8, 4, 3] }\nuav: { radius: 0.1 }\n"
           "swarm: { count: 1, leader_start: [-3, 0, 1] }\nmission: { goal: [7, 0, 1] }\n"
           "obstacles:\n  - box: { min: [2, -1, 0], max: [3, 1, 2] }\n  - box: { min: [5, 2, 0], max: [5.1, 3, 2] }\n";
  }
  ~RunFolder() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool HaveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string PlotError(const fs::path& dir) {
  try {
    PlotRun(dir);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PlotRun, WritesThreeFiguresAsPngAndSvg) {
  if (!HaveGnuplot()) GTEST_SKIP() << "gnuplot not installed (apt-get install gnuplot-nox)";
  RunFolder run;
  const auto written = PlotRun(run.dir);
  ASSERT_EQ(written.size(), 6u);
  for (const char* name : {"trajectories", "topview", "separation"}) {
    const std::string png = Read(run.dir / fmt::format("{}.png", name));
    ASSERT_GT(png.size(), 1000u) << name;
    EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n") << name;
    const std::string svg = Read(run.dir / fmt::format("{}.svg", name));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
  }
  // scenario text reaches the figures as text, escaped for SVG
  EXPECT_NE(Read(run.dir / "topview.svg").find("it's &lt;b>a&lt;/b> {test}"), std::string::npos);
  // the paper's followers: 2 and 4
  const std::string trajectories = Read(run.dir / "trajectories.svg");
  EXPECT_NE(trajectories.find("UAV 2"), std::string::npos);
  EXPECT_NE(trajectories.find("UAV 4"), std::string::npos);
  EXPECT_EQ(trajectories.find("UAV 1 "), std::string::npos);
  // nothing left under a temporary name
  for (const auto& entry : fs::directory_iterator(run.dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
}

TEST(PlotRun, FallsBackToTheFirstTwoFollowers) {
  if (!HaveGnuplot()) GTEST_SKIP() << "gnuplot not installed (apt-get install gnuplot-nox)";
  RunFolder run(3);
  PlotRun(run.dir);
  const std::string trajectories = Read(run.dir / "trajectories.svg");
  EXPECT_NE(trajectories.find("UAV 1 "), std::string::npos);
  EXPECT_NE(trajectories.find("UAV 2 "), std::string::npos);
}

TEST(PlotRun, SaysWhenGnuplotIsMissing) {
  RunFolder run;
  ASSERT_EQ(setenv("TRIFLOCK_GNUPLOT", "/nonexistent/gnuplot", 1), 0);
  const std::string error = PlotError(run.dir);
  unsetenv("TRIFLOCK_GNUPLOT");
  EXPECT_NE(error.find("gnuplot not found"), std::string::npos) << error;
  EXPECT_NE(error.find("gnuplot-nox"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(run.dir / "topview.png"));
}

TEST(PlotRun, NamesAMissingOrMalformedInput) {
  if (!HaveGnuplot()) GTEST_SKIP() << "gnuplot not installed (apt-get install gnuplot-nox)";
  RunFolder run;
  fs::remove(run.dir / "timeseries.csv");
  EXPECT_NE(PlotError(run.dir).find("timeseries.csv: cannot open"), std::string::npos);
  std::ofstream(run.dir / "trajectory.csv", std::ios::app) << "1.0,3,oops,0,0,cruise,1\n";
  const std::string error = PlotError(run.dir);
  EXPECT_NE(error.find("trajectory.csv:1007: field 'x' is not a number: 'oops'"), std::string::npos) << error;
  std::ofstream(run.dir / "trajectory.csv") << "t,x\n";
  EXPECT_NE(PlotError(run.dir).find("header has no column 'id'"), std::string::npos);
}

TEST(PlotRun, ReadsTheScenarioThroughTheLoader) {
  if (!HaveGnuplot()) GTEST_SKIP() << "gnuplot not installed (apt-get install gnuplot-nox)";
  RunFolder run;
  std::ofstream(run.dir / "scenario.resolved.yaml", std::ios::app) << "swarm: { count: 2 }\n";
  const std::string error = PlotError(run.dir);
  // the loader's FILE:LINE:COLUMN: KEY: MESSAGE
  EXPECT_NE(error.find("scenario.resolved.yaml:10:1: swarm: duplicate key"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(run.dir / "topview.png"));
}

TEST(PlotRun, NamesTheFileItCannotWrite) {
  if (!HaveGnuplot()) GTEST_SKIP() << "gnuplot not installed (apt-get install gnuplot-nox)";
  RunFolder run;
  fs::permissions(run.dir, fs::perms::owner_read | fs::perms::owner_exec);
  const bool enforced = !std::ofstream(run.dir / "probe");
  if (!enforced) {
    fs::permissions(run.dir, fs::perms::owner_all);
    GTEST_SKIP() << "running as root: folder permissions are not enforced";
  }
  try {
    PlotRun(run.dir);
    ADD_FAILURE() << "wrote into a read-only folder";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.path.parent_path(), run.dir);
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
  fs::permissions(run.dir, fs::perms::owner_all);
  EXPECT_FALSE(fs::exists(run.dir / "topview.png"));
}

TEST(PlotRun, ReportsGnuplotsOwnError) {
  RunFolder run;
  const fs::path fake = run.dir / "fake-gnuplot";
  std::ofstream(fake) << "#!/bin/sh\necho 'line 3: unknown terminal' >&2\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  ASSERT_EQ(setenv("TRIFLOCK_GNUPLOT", fake.c_str(), 1), 0);
  const std::string error = PlotError(run.dir);
  unsetenv("TRIFLOCK_GNUPLOT");
  EXPECT_NE(error.find("gnuplot failed (exit status 1)"), std::string::npos) << error;
  EXPECT_NE(error.find("unknown terminal"), std::string::npos) << error;
}

}  // namespace
}  // namespace triflock::io
