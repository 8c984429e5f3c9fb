// Scenario text before and while yaml-cpp reads it: the checks that refuse
// hostile input cheaply (docs/robustness.md, "Hostile input"). Internal to the loader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>

#include "document.hpp"

namespace triflock::scenario::detail {

// Refuses text over kMaxScenarioBytes, control characters, malformed UTF-8,
// tab indentation and flow collections nested deeper than kMaxNesting, with
// the line and column of the first offence in `file`.
void CheckText(std::string_view text, const std::string& file);

// Parses one YAML document, refusing aliases, a second document, and more
// nesting or nodes than the limits of scenario.hpp. Errors name `key` and lie
// in `file`, the text starting `first_line_column` columns into its first line.
YAML::Node ParseYaml(const std::string& text, const Path& key, const std::string& file, int first_line_column);

}  // namespace triflock::scenario::detail
