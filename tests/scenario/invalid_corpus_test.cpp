// Every file in tests/data/invalid/ must be rejected with the error placed
// where its first line says: "# expect: LINE:COLUMN KEY" (KEY may be empty).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {
namespace {

const std::filesystem::path kCorpus = std::filesystem::path(TRIFLOCK_SOURCE_DIR) / "tests" / "data" / "invalid";

std::vector<std::filesystem::path> CorpusFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

struct Expectation {
  int line = 0;
  int column = 0;
  std::string key;
};

Expectation ReadExpectation(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  std::getline(in, first);
  const std::string prefix = "# expect: ";
  EXPECT_EQ(first.rfind(prefix, 0), 0u) << file << " must start with \"" << prefix << "LINE:COLUMN KEY\"";
  Expectation expect;
  const std::string rest = first.substr(std::min(first.size(), prefix.size()));
  const std::size_t colon = rest.find(':');
  const std::size_t space = rest.find(' ');
  expect.line = std::stoi(rest.substr(0, colon));
  expect.column = std::stoi(rest.substr(colon + 1, space == std::string::npos ? std::string::npos : space - colon - 1));
  if (space != std::string::npos) expect.key = rest.substr(space + 1);
  return expect;
}

class InvalidScenario : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(InvalidScenario, IsRejectedAtTheExpectedPlace) {
  const std::filesystem::path& file = GetParam();
  const Expectation expect = ReadExpectation(file);
  try {
    const sim::WorldDef world = LoadScenarioFile(file);
    FAIL() << file << " loaded, but must be rejected";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.file, file.string());
    EXPECT_EQ(error.line, expect.line) << error.what();
    EXPECT_EQ(error.column, expect.column) << error.what();
    EXPECT_EQ(error.key, expect.key) << error.what();
    EXPECT_FALSE(error.message.empty());
    // what() is FILE:LINE:COLUMN: [KEY: ]MESSAGE
    const std::string where =
        file.string() + ":" + std::to_string(expect.line) + ":" + std::to_string(expect.column) + ": ";
    EXPECT_EQ(std::string(error.what()), where + (expect.key.empty() ? "" : expect.key + ": ") + error.message);
  }
}

std::string TestName(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string name = info.param.stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidScenario, ::testing::ValuesIn(CorpusFiles()), TestName);

TEST(InvalidScenarioCorpus, CoversManyCases) { EXPECT_GE(CorpusFiles().size(), 40u); }

TEST(InvalidScenarioCorpus, ZeroByteFileFailsAtTheStart) {
  try {
    LoadScenarioText("", "empty.yaml");
    FAIL() << "an empty file loaded";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line, 1);
    EXPECT_EQ(error.column, 1);
    EXPECT_EQ(error.key, "");
    EXPECT_EQ(error.file, "empty.yaml");
  }
}

TEST(InvalidScenarioCorpus, MissingFileHasNoPosition) {
  try {
    LoadScenarioFile(kCorpus / "does-not-exist.yaml");
    FAIL() << "a missing file loaded";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line, 0);
    EXPECT_EQ(std::string(error.what()).rfind((kCorpus / "does-not-exist.yaml").string() + ": cannot read", 0), 0u)
        << error.what();
  }
}

}  // namespace
}  // namespace triflock::scenario
