// `triflock compare` from the command line (docs/compare.md).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "triflock/io/compare.hpp"

namespace triflock::test {
namespace {

// two tiny worlds, written once for every test here
const fs::path& TwoWorlds() {
  static const fs::path dir = GeneratedWorlds("compare-worlds", 2);
  return dir;
}

const std::vector<std::string> kAlgorithms = {"epbha", "reynolds"};

TEST(CompareCli, WritesARowARunATableAndAPage) {
  const fs::path out = ScratchDir("compare-out");
  const int code = Triflock({"compare", TwoWorlds().string(), "--algorithms", "epbha,reynolds", "--seeds", "1..2",
                             "-j", "2", "-o", out.string()},
                            out.string() + "-log");
  EXPECT_TRUE(code == 0 || code == 1) << code << ReadFile(out.string() + "-log.stderr");

  // compare.csv: scenario x algorithm x seed, in that order
  const auto lines = Lines(ReadFile(out / "compare.csv"));
  ASSERT_EQ(lines.size(), 9u);  // 2 worlds x 2 algorithms x 2 seeds
  EXPECT_EQ(lines[0], std::string(io::kCompareCsvHeader));
  const auto header = Split(lines[0]);
  const auto worlds = Lines(ReadFile(TwoWorlds() / "worlds.csv"));
  const std::string html = ReadFile(out / "compare.html");
  bool all_ok = true;
  for (std::size_t k = 0; k < 8; ++k) {
    const auto f = Split(lines[k + 1]);
    ASSERT_EQ(f.size(), header.size()) << lines[k + 1];
    const std::string scenario = Split(worlds[k / 4 + 1])[0];
    const std::string algorithm = kAlgorithms[(k / 2) % 2];
    const std::string seed = std::to_string(k % 2 + 1);
    EXPECT_EQ(f[0], scenario);
    EXPECT_EQ(f[1], algorithm);
    EXPECT_EQ(f[2], seed);
    EXPECT_TRUE(f[3] == "0" || f[3] == "1") << lines[k + 1];  // every run finished
    EXPECT_EQ(f[4] == "1", f[3] == "0");                       // success iff exit 0
    all_ok = all_ok && f[4] == "1";
    EXPECT_EQ(f[5], "3");  // uav_count
    for (std::size_t c = 12; c < 24; ++c) EXPECT_FALSE(f[c].empty()) << header[c] << ": " << lines[k + 1];
    // the run's folder is kept with its report, and the page links it
    const std::string report = "runs/" + algorithm + "/" + scenario + "-s" + seed + "/report.html";
    EXPECT_EQ(f.back(), report);
    EXPECT_TRUE(fs::is_regular_file(out / report)) << report;
    EXPECT_TRUE(fs::exists(out / "runs" / algorithm / (scenario + "-s" + seed) / "metrics.json"));
    EXPECT_NE(html.find("\"report\":\"" + report + "\""), std::string::npos) << report;
  }
  EXPECT_EQ(code, all_ok ? 0 : 1);

  // compare.md: a row an algorithm, in the order given, with four runs each
  const auto md = Lines(ReadFile(out / "compare.md"));
  std::vector<std::string> rows;
  for (const std::string& line : md) {
    if (line.rfind("| epbha |", 0) == 0 || line.rfind("| reynolds |", 0) == 0) rows.push_back(line);
  }
  ASSERT_EQ(rows.size(), 2u) << ReadFile(out / "compare.md");
  EXPECT_EQ(rows[0].rfind("| epbha | 4 | ", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("| reynolds | 4 | ", 0), 0u) << rows[1];
  for (const char* column : {"success", "contacts", "time to goal", "order", "safety", "union", "fitness", "messages"}) {
    EXPECT_NE(ReadFile(out / "compare.md").find(column), std::string::npos) << column;
  }

  // self-contained: no script or stylesheet from elsewhere
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST(CompareCli, SameInputsSameBytesWhateverTheJobs) {
  auto files = [](int jobs) {
    const fs::path out = ScratchDir("compare-j" + std::to_string(jobs));
    Triflock({"compare", TwoWorlds().string(), "--algorithms", "reynolds,epbha", "-j", std::to_string(jobs), "-o",
              out.string()},
             out.string() + "-log");
    return ReadFile(out / "compare.csv") + ReadFile(out / "compare.md") + ReadFile(out / "compare.html");
  };
  const std::string one = files(1);
  EXPECT_EQ(Lines(one).front(), std::string(io::kCompareCsvHeader));
  EXPECT_EQ(one, files(2));
}

TEST(CompareCli, AFailedRunCountsAndIsNamed) {
  const fs::path out = ScratchDir("compare-fail");
  EXPECT_EQ(Triflock({"compare", TwoWorlds().string(), "--algorithms", "epbha", "--set", "sim.max_time=1", "-o",
                      out.string()},
                     out.string() + "-log"),
            1);
  const auto lines = Lines(ReadFile(out / "compare.csv"));
  ASSERT_EQ(lines.size(), 3u);
  const std::string md = ReadFile(out / "compare.md");
  EXPECT_NE(md.find("| epbha | 2 | 0 (0.0 %) | 2 (0) |"), std::string::npos) << md;
  EXPECT_NE(md.find("Failed runs:"), std::string::npos) << md;
  EXPECT_NE(md.find("team goal not reached"), std::string::npos) << md;
}

TEST(CompareCli, AnUnknownAlgorithmIsAUsageError) {
  const fs::path out = ScratchDir("compare-bad");
  EXPECT_EQ(Triflock({"compare", TwoWorlds().string(), "--algorithms", "epbha,boids", "-o", out.string()},
                     out.string() + "-1"),
            2);
  const std::string err = ReadFile(out.string() + "-1.stderr");
  EXPECT_NE(err.find("'boids' is not an algorithm"), std::string::npos) << err;
  EXPECT_NE(err.find("epbha, reynolds, olfati-saber, vasarhelyi"), std::string::npos) << err;
  EXPECT_EQ(Triflock({"compare", TwoWorlds().string(), "--algorithms", "epbha,epbha", "-o", out.string()},
                     out.string() + "-2"),
            2);
  EXPECT_EQ(Triflock({"compare", TwoWorlds().string(), "-o", out.string()}, out.string() + "-3"), 2);
  EXPECT_EQ(Triflock({"compare", (out / "missing.yaml").string(), "--algorithms", "epbha", "-o", out.string()},
                     out.string() + "-4"),
            2);
  EXPECT_NE(ReadFile(out.string() + "-4.stderr").find("compare: "), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "compare.csv"));
}

TEST(CompareCli, AnOutputThatCannotBeMadeExitsThreeNamingIt) {
  const fs::path dir = ScratchDir("compare-unwritable");
  fs::create_directories(dir);
  { std::ofstream(dir / "file") << "not a folder\n"; }
  const fs::path out = dir / "file" / "out";
  EXPECT_EQ(Triflock({"compare", TwoWorlds().string(), "--algorithms", "epbha", "-o", out.string()}, dir / "log"), 3);
  EXPECT_NE(ReadFile(dir / "log.stderr").find(out.string()), std::string::npos) << ReadFile(dir / "log.stderr");
}

}  // namespace
}  // namespace triflock::test
