// One YAML scalar read as a value of scenario format 1: numbers, integers,
// booleans and strings, with the messages of docs/scenario-format.md. Internal to the loader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "document.hpp"

namespace triflock::scenario::detail {

// A plain (unquoted, untagged) scalar, as numbers and booleans must be;
// `expected` names the form in messages ("a number").
std::string PlainScalar(const Document& doc, const Path& path, const YAML::Node& node, const char* expected);
// A string, quoted or not.
std::string StringScalar(const Document& doc, const Path& path, const YAML::Node& node);
// A finite number.
double NumberScalar(const Document& doc, const Path& path, const YAML::Node& node);
std::int64_t IntegerScalar(const Document& doc, const Path& path, const YAML::Node& node);
std::uint64_t UnsignedScalar(const Document& doc, const Path& path, const YAML::Node& node);
bool BoolScalar(const Document& doc, const Path& path, const YAML::Node& node);

}  // namespace triflock::scenario::detail
