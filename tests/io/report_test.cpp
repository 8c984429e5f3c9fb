#include "triflock/io/report.hpp"

#include <gtest/gtest.h>

#include <string>

namespace triflock::io {
namespace {

TEST(ReportTemplate, HoldsThePlaceholderOnceAndIsOneFile) {
  const std::string_view page = ReportTemplate();
  ASSERT_GT(page.size(), 1000u);
  EXPECT_EQ(page.substr(0, 15), "<!doctype html>");
  const std::size_t at = page.find(kReportDataPlaceholder);
  ASSERT_NE(at, std::string_view::npos);
  EXPECT_EQ(page.find(kReportDataPlaceholder, at + 1), std::string_view::npos);
  // self-contained: no script or stylesheet loaded from elsewhere
  EXPECT_EQ(page.find("<script src"), std::string_view::npos);
  EXPECT_EQ(page.find("<link rel=\"stylesheet\""), std::string_view::npos);
}

TEST(EscapeJsonForScript, LeavesNoLessThanAndNoLineSeparators) {
  EXPECT_EQ(EscapeJsonForScript(R"({"a":"</script><!--"})"), R"({"a":"\u003c/script>\u003c!--"})");
  EXPECT_EQ(EscapeJsonForScript("\"x\xE2\x80\xA8y\xE2\x80\xA9z\""), R"("x\u2028y\u2029z")");
  // other three-byte characters stay as they are
  EXPECT_EQ(EscapeJsonForScript("\"\xE2\x80\x94\""), "\"\xE2\x80\x94\"");
  EXPECT_EQ(EscapeJsonForScript(""), "");
}

TEST(RenderReport, EmbedsTheDataAsInertScriptText) {
  nlohmann::json data = {{"format", "triflock-report/1"},
                         {"name", "<img src=x onerror=alert(1)></script><script>alert(2)</script>"},
                         {"uav_radius", 0.1}};
  const std::string page = RenderReport(data);
  const std::string_view templ = ReportTemplate();
  EXPECT_EQ(page.find("__TRIFLOCK_DATA__"), std::string::npos);
  const std::string open = R"(<script type="application/json" id="triflock-data">)";
  const std::size_t begin = page.find(open);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t body = begin + open.size();
  const std::size_t end = page.find("</script>", body);
  ASSERT_NE(end, std::string::npos);
  const std::string text = page.substr(body, end - body);
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text), data);
  // everything around the data is the template, unchanged
  EXPECT_EQ(page.size(), templ.size() - std::string_view("__TRIFLOCK_DATA__").size() + text.size());
  EXPECT_EQ(page.substr(0, body), templ.substr(0, body));
}

TEST(RenderReport, ReplacesInvalidUtf8InsteadOfThrowing) {
  nlohmann::json data = {{"name", std::string("bad \xFF byte")}};
  const std::string page = RenderReport(data);
  EXPECT_NE(page.find("bad \xEF\xBF\xBD byte"), std::string::npos);
}

TEST(RenderReport, AcceptsOrderedJson) {
  nlohmann::ordered_json data = {{"format", "triflock-report/1"}, {"name", "a\xE2\x80\xA8" "b"}};
  const std::string page = RenderReport(data);
  EXPECT_NE(page.find(R"("name":"a\u2028b")"), std::string::npos);
}

}  // namespace
}  // namespace triflock::io
