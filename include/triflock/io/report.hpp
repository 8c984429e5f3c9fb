// The browser report: one self-contained HTML file (the viewer/ app, embedded into the binary at
// build time) with one run's data inside. The data's layout is docs/report-data.md.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace triflock::io {

// The exact text in the template that RenderReport replaces.
inline constexpr std::string_view kReportDataPlaceholder =
    R"(<script type="application/json" id="triflock-data">__TRIFLOCK_DATA__</script>)";

// The embedded template (viewer/dist/report.html as built), with its data placeholder.
std::string_view ReportTemplate();

// `json` made safe as the text of a <script> element: every '<' becomes \u003c (so no
// "</script>" or "<!--" can appear), U+2028 and U+2029 become \u2028 and \u2029. JSON-equivalent.
std::string EscapeJsonForScript(std::string_view json);

// The report: the template with `data` (a triflock-report/1 object) in place of the placeholder.
// Strings that are not valid UTF-8 are written with U+FFFD in place of the bad bytes.
std::string RenderReport(const nlohmann::json& data);
std::string RenderReport(const nlohmann::ordered_json& data);

}  // namespace triflock::io
