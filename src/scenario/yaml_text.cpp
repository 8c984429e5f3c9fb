// The scenario text before and while yaml-cpp reads it (docs/robustness.md,
// "Hostile input"): byte and nesting checks on the text, then limits on the
// parser's events before any node is built.
#include "yaml_text.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <cstdint>
#include <sstream>

#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario::detail {

namespace {

// The length of the UTF-8 sequence that starts at text[i] (a byte >= 0x80),
// or 0 if it is malformed.
std::size_t Utf8Length(std::string_view text, std::size_t i) {
  const auto byte = static_cast<unsigned char>(text[i]);
  const std::size_t length = byte >= 0xf0 && byte <= 0xf4 ? 4 : byte >= 0xe0 ? 3 : byte >= 0xc2 && byte < 0xe0 ? 2 : 0;
  if (length == 0 || i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) return 0;
  }
  return length;
}

}  // namespace


// Rejects control characters and malformed UTF-8, which YAML does not allow
// and yaml-cpp reports confusingly (binary files), and flow collections nested
// deeper than kMaxNesting: yaml-cpp scans a flow collection to its end before
// it reports anything, so a file of a million `[` would cost minutes and
// gigabytes there. The nesting is counted lexically (quotes and comments
// skipped, `[` and `{` only where a node may start); block nesting is
// counted on yaml-cpp's events (EventCheck).
void CheckText(std::string_view text, const std::string& file) {
  if (text.size() > kMaxScenarioBytes) {
    throw ScenarioError(file, 1, 1, "", fmt::format("too large: a scenario is at most {} MiB", kMaxScenarioBytes >> 20));
  }
  int line = 1;
  int column = 1;
  bool indenting = true;  // still in the line's leading whitespace
  int tab_column = 0;     // column of a tab in it, or 0
  // the lexical nesting count
  int flow_depth = 0;
  char quote = 0;         // ' or " inside a quoted scalar
  bool escaped = false;   // after a backslash in a double-quoted scalar
  bool comment = false;
  bool node_start = true;   // a node may start at the next non-space character
  bool after_space = true;  // the previous character was a space or the line start
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t length = 1;
    if (byte == '\n') {
      ++line;
      column = 1;
      indenting = true;
      tab_column = 0;
      comment = false;
      escaped = false;
      if (quote == 0) node_start = true;
      after_space = true;
      ++i;
      continue;
    }
    if (indenting) {
      if (byte == '\t' && tab_column == 0) tab_column = column;
      if (byte != ' ' && byte != '\t' && byte != '\r') {
        indenting = false;
        if (tab_column != 0 && byte != '#') {
          throw ScenarioError(file, line, tab_column, "", "a tab indents this line; YAML indents with spaces");
        }
      }
    }
    if ((byte < 0x20 && byte != '\t' && byte != '\r') || byte == 0x7f) {
      throw ScenarioError(file, line, column, "",
                          fmt::format("control character 0x{:02x}: a scenario is UTF-8 text", byte));
    }
    if (byte >= 0x80) {
      length = Utf8Length(text, i);
      if (length == 0) {
        throw ScenarioError(file, line, column, "",
                            fmt::format("invalid UTF-8 byte 0x{:02x}: a scenario is UTF-8 text", byte));
      }
    }
    // nesting
    if (comment) {
    } else if (quote == '"') {
      if (escaped) {
        escaped = false;
      } else if (byte == '\\') {
        escaped = true;
      } else if (byte == '"') {
        quote = 0;
      }
    } else if (quote == '\'') {
      if (byte == '\'') {
        if (i + 1 < text.size() && text[i + 1] == '\'') {
          length = 2;  // '' is a quote inside the scalar
          ++column;
        } else {
          quote = 0;
        }
      }
    } else if (byte == ' ' || byte == '\t' || byte == '\r') {
      after_space = true;
      i += length;
      ++column;
      continue;
    } else if (byte == '#' && after_space) {
      comment = true;
    } else if ((byte == '[' || byte == '{') && (node_start || flow_depth > 0)) {
      if (++flow_depth > kMaxNesting) {
        throw ScenarioError(file, line, column, "",
                            fmt::format("lists and mappings nested deeper than {} levels", kMaxNesting));
      }
      node_start = true;
    } else if ((byte == ']' || byte == '}') && flow_depth > 0) {
      --flow_depth;
      node_start = false;
    } else if ((byte == '"' || byte == '\'') && node_start) {
      quote = static_cast<char>(byte);
      node_start = false;
    } else {
      // after `key:`, `- `, `? ` and, inside a flow collection, `,` a node may start
      node_start = byte == ':' || byte == '-' || byte == '?' || (byte == ',' && flow_depth > 0);
    }
    after_space = false;
    i += length;
    ++column;
  }
}

namespace {

// A document yaml-cpp parsed but triflock refuses, found on its events.
struct Refused {
  YAML::Mark mark;
  std::string message;
};

// Refuses, on the parser's events and before any node is built:
//  - aliases: a few lines of anchors and aliases can stand for an
//    exponentially large tree ("billion laughs");
//  - more than one document per file;
//  - nesting deeper than kMaxNesting and more than kMaxYamlNodes nodes.
class EventCheck : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) throw Refused{mark, "a scenario is one YAML document; remove this `---`"};
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw Refused{mark, "YAML aliases (*name) are not supported; write the value out"};
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    Node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Open(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Open(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void Node(const YAML::Mark& mark) {
    if (++nodes_ > kMaxYamlNodes) {
      throw Refused{mark, fmt::format("more than {} YAML nodes; a scenario is not that large", kMaxYamlNodes)};
    }
  }
  void Open(const YAML::Mark& mark) {
    Node(mark);
    if (++depth_ > kMaxNesting) {
      throw Refused{mark, fmt::format("lists and mappings nested deeper than {} levels", kMaxNesting)};
    }
  }

  int documents_ = 0;
  int depth_ = 0;
  std::int64_t nodes_ = 0;
};

}  // namespace

YAML::Node ParseYaml(const std::string& text, const Path& key, const std::string& file, int first_line_column) {
  const auto error_at = [&](const YAML::Mark& mark, const std::string& message) {
    const Location where = Place(file, first_line_column, mark);
    return ScenarioError(where.file, where.line, where.column, Join(key), message);
  };
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    EventCheck check;
    while (parser.HandleNextDocument(check)) {
    }
    return YAML::Load(text);
  } catch (const Refused& refused) {
    throw error_at(refused.mark, refused.message);
  } catch (const YAML::DeepRecursion& error) {
    throw error_at(error.mark, fmt::format("lists and mappings nested deeper than {} levels", kMaxNesting));
  } catch (const YAML::Exception& error) {
    throw error_at(error.mark, "invalid YAML: " + error.msg);
  }
}

}  // namespace triflock::scenario::detail
