// The views of a comparison on hand-made rows (docs/compare.md).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "triflock/io/compare.hpp"

namespace triflock::io {
namespace {

CompareRow Row(std::string algorithm, std::uint64_t seed, int exit, bool success, std::optional<double> time,
               double order, std::int64_t contacts) {
  CompareRow row;
  SweepRow& r = row.run;
  r.scenario = "w";
  r.algorithm = std::move(algorithm);
  r.seed = seed;
  r.exit = exit;
  r.success = success;
  r.uav_count = 3;
  r.goals_reached = success ? 3 : 1;
  r.uav_obstacle = 0;
  r.uav_uav = contacts;
  r.messages_sent = 100 * static_cast<std::int64_t>(seed);
  r.time_to_goal_s = time;
  r.completion_time_s = success ? time : std::nullopt;
  for (auto& v : r.swarm) v = 0.5;
  r.swarm[1] = order;  // order
  row.report = "runs/" + r.algorithm + "/w-s" + std::to_string(seed) + "/report.html";
  return row;
}

// a run that wrote no metrics
CompareRow Crashed(std::string algorithm, std::uint64_t seed) {
  CompareRow row;
  row.run.scenario = "w";
  row.run.algorithm = std::move(algorithm);
  row.run.seed = seed;
  row.run.exit = 139;
  return row;
}

TEST(CompareAlgorithms, NamesAreCheckedInTheirOrder) {
  EXPECT_EQ(ParseAlgorithms("vasarhelyi,epbha"), (std::vector<std::string>{"vasarhelyi", "epbha"}));
  EXPECT_EQ(ParseAlgorithms("olfati-saber"), (std::vector<std::string>{"olfati-saber"}));
  EXPECT_THROW(ParseAlgorithms(""), std::invalid_argument);
  EXPECT_THROW(ParseAlgorithms("epbha,"), std::invalid_argument);
  EXPECT_THROW(ParseAlgorithms("Reynolds"), std::invalid_argument);
  EXPECT_THROW(ParseAlgorithms("reynolds,reynolds"), std::invalid_argument);
}

TEST(CompareSummary, MediansRatesAndFailures) {
  const std::vector<CompareRow> rows = {Row("a", 1, 0, true, 10.0, 0.9, 0), Row("a", 2, 1, false, std::nullopt, 0.5, 2),
                                        Row("a", 3, 0, true, 20.0, 0.7, 0), Crashed("a", 4),
                                        Row("b", 1, 0, true, 5.0, 0.2, 0)};
  const auto s = SummarizeCompare(rows, {"a", "b"});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].runs, 4);
  EXPECT_EQ(s[0].succeeded, 2);
  EXPECT_EQ(s[0].errors, 1);
  EXPECT_EQ(s[0].goal_reached, 2);
  EXPECT_EQ(s[0].uav_uav, 2);
  EXPECT_EQ(s[0].runs_with_contacts, 1);
  EXPECT_DOUBLE_EQ(*s[0].time_to_goal_s, 15.0);  // over the two that reached it
  EXPECT_DOUBLE_EQ(*s[0].order, 0.7);            // over the three with metrics
  EXPECT_DOUBLE_EQ(*s[0].messages_sent, 200.0);
  EXPECT_EQ(s[1].runs, 1);
  EXPECT_DOUBLE_EQ(*s[1].order, 0.2);

  const std::string md = CompareMarkdown(rows, {"a", "b"});
  EXPECT_NE(md.find("| a | 4 | 2 (50.0 %) | 2 (1) | 0 / 2 (1) | 15.00 | 2 | 0.700 | 0.500 | 0.500 | 0.500 | 200 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| b | 1 | 1 (100.0 %) | 0 (0) |"), std::string::npos) << md;
  EXPECT_NE(md.find("- a, [w (seed 2)](runs/a/w-s2/report.html): team goal not reached"), std::string::npos) << md;
  EXPECT_NE(md.find("- a, w (seed 4): did not finish (exit 139)"), std::string::npos) << md;

  const std::string csv = CompareCsv(rows);
  EXPECT_NE(csv.find("\nw,a,4,139,0,,,,,,,,,,,,,,,,,,,,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nw,a,1,0,1,3,3,0,0,10,10,100,0.500000,0.900000,"), std::string::npos) << csv;
}

TEST(ComparePage, HoldsTheDataAsTextOnly) {
  std::vector<CompareRow> rows = {Row("a", 1, 0, true, 10.0, 0.9, 0)};
  rows[0].run.scenario = "</script><img src=x onerror=alert(1)>";
  const std::string html = CompareHtml(CompareData(rows, {"a"}));
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("\\u003c/script>\\u003cimg"), std::string::npos);
  EXPECT_EQ(html, CompareHtml(CompareData(rows, {"a"})));
}

}  // namespace
}  // namespace triflock::io
