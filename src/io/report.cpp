#include "triflock/io/report.hpp"

#include <stdexcept>

// the template's bytes, placed by the generated report_template.S (cmake/report_template.cmake)
extern "C" const char triflock_report_template_begin[];
extern "C" const char triflock_report_template_end[];

namespace triflock::io {
namespace {

constexpr std::string_view kToken = "__TRIFLOCK_DATA__";

std::string Render(const std::string& json) {
  const std::string_view page = ReportTemplate();
  const std::size_t tag = page.find(kReportDataPlaceholder);
  if (tag == std::string_view::npos) {
    throw std::logic_error("report template: the data placeholder is missing (rebuild viewer/)");
  }
  const std::size_t token = tag + kReportDataPlaceholder.find(kToken);
  std::string escaped = EscapeJsonForScript(json);
  std::string out;
  out.reserve(page.size() + escaped.size());
  out.append(page.substr(0, token));
  out.append(escaped);
  out.append(page.substr(token + kToken.size()));
  return out;
}

}  // namespace

std::string_view ReportTemplate() {
  return {triflock_report_template_begin,
          static_cast<std::size_t>(triflock_report_template_end - triflock_report_template_begin)};
}

std::string EscapeJsonForScript(std::string_view json) {
  std::string out;
  out.reserve(json.size() + json.size() / 64);
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '<') {
      out.append("\\u003c");
    } else if (c == '\xE2' && i + 2 < json.size() && json[i + 1] == '\x80' &&
               (json[i + 2] == '\xA8' || json[i + 2] == '\xA9')) {
      // U+2028 LINE SEPARATOR, U+2029 PARAGRAPH SEPARATOR: only ever inside JSON strings
      out.append(json[i + 2] == '\xA8' ? "\\u2028" : "\\u2029");
      i += 2;
    } else {
      out.push_back(c);
    }
  }
  return out;
}

std::string RenderReport(const nlohmann::json& data) {
  return Render(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

std::string RenderReport(const nlohmann::ordered_json& data) {
  return Render(data.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
}

}  // namespace triflock::io
