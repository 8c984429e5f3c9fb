// Hostile input against the real binary: every invalid scenario of the corpus
// (tests/data/invalid/), and generated monsters (a 10^6-node alias bomb, 50 MB
// of garbage, an oversized file), is answered by `triflock run` and
// `triflock validate` with exit 2 and one stderr line
// "FILE:LINE:COLUMN: KEY: MESSAGE", quickly, and `run` leaves no result behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "process.hpp"

namespace triflock::test {
namespace {

const fs::path kCorpus = fs::path(TRIFLOCK_SOURCE_DIR) / "tests" / "data" / "invalid";
// s: a guard against hangs, not a benchmark (the sub-second answer is measured on an idle machine;
// ctest runs this beside other heavy tests on two cores)
constexpr double kAnswerWithin = 5.0;

std::vector<fs::path> CorpusFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// "LINE:COLUMN KEY" from the corpus file's first line, "# expect: LINE:COLUMN KEY".
std::string ExpectedPrefix(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  std::getline(in, first);
  const std::string rest = first.substr(std::string("# expect: ").size());
  const std::size_t space = rest.find(' ');
  const std::string where = rest.substr(0, space);
  const std::string key = space == std::string::npos ? "" : rest.substr(space + 1);
  return file.string() + ":" + where + ": " + (key.empty() ? "" : key + ": ");
}

// Everything a rejected scenario must satisfy; `prefix` is what its line starts with.
void ExpectRejected(Child& child, const std::string& prefix, const std::string& what) {
  ASSERT_TRUE(child.Wait(std::chrono::duration<double>(30 * kSlowdown))) << what << ": still running after 30 s";
  EXPECT_EQ(child.exit_code(), 2) << what << "\n" << child.stderr_text();
  const std::string err = child.stderr_text();
  ASSERT_FALSE(err.empty()) << what;
  EXPECT_EQ(err.back(), '\n') << what;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << what << ": more than one line:\n" << err;
  EXPECT_EQ(err.rfind(prefix, 0), 0u) << what << "\n  got:      " << err << "  expected: " << prefix << "...";
  // FILE:LINE:COLUMN: then a message
  static const std::regex kShape(R"(^.+:[0-9]+:[0-9]+: \S.*\n$)");
  EXPECT_TRUE(std::regex_match(err, kShape)) << what << ": " << err;
  EXPECT_EQ(child.stdout_text(), "") << what;
  EXPECT_LT(child.wall_s(), kAnswerWithin * kSlowdown) << what << " took " << child.wall_s() << " s";
}

// `run BAD -o DIR` writes nothing: no folder, or an empty one.
void ExpectNoResult(const fs::path& dir, const std::string& what) {
  if (!fs::exists(dir)) return;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    ADD_FAILURE() << what << " left " << entry.path();
  }
}

void ExpectRunAndValidateReject(const fs::path& file, const std::string& prefix, const std::string& name) {
  const fs::path scratch = ScratchDir("hostile-" + name);
  const fs::path out = scratch / "run";
  {
    Child run({"run", file.string(), "-o", out.string(), "--quiet"}, scratch / "run-log");
    ExpectRejected(run, prefix, "run " + file.string());
  }
  ExpectNoResult(out, "run " + file.string());
  {
    Child validate({"validate", file.string()}, scratch / "validate-log");
    ExpectRejected(validate, prefix, "validate " + file.string());
  }
  fs::remove_all(scratch);
}

class HostileCorpus : public ::testing::TestWithParam<fs::path> {};

TEST_P(HostileCorpus, RejectedByTheBinaryInOneLineWithoutOutput) {
  ExpectRunAndValidateReject(GetParam(), ExpectedPrefix(GetParam()), GetParam().stem().string());
}

std::string TestName(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name = info.param.stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileCorpus, ::testing::ValuesIn(CorpusFiles()), TestName);

TEST(HostileInput, CorpusIsLarge) { EXPECT_GE(CorpusFiles().size(), 40u); }

constexpr const char* kHead =
    "format: triflock/1\n"
    "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n";

// A generated scenario file, removed again at the end of the test.
class Generated {
 public:
  Generated(const std::string& name, const std::string& text)
      : dir_(ScratchDir("generated-" + name)), file_(dir_ / (name + ".yaml")) {
    fs::create_directories(dir_);
    std::ofstream(file_, std::ios::binary) << text;
  }
  ~Generated() { fs::remove_all(dir_); }
  const fs::path& file() const { return file_; }
  std::string string() const { return file_.string(); }

 private:
  fs::path dir_;
  fs::path file_;
};

TEST(HostileInput, AbsurdCount) {
  const Generated file("count", std::string(kHead) + "swarm: {count: 100000000000}\nmission: {goal: [12, 0, 1.2]}\n");
  ExpectRunAndValidateReject(file.file(), file.string() + ":3:16: swarm.count: ", "count");
  // in range, but ten million UAVs cannot fit in this arena
  const Generated in_range("count-in-range",
                           std::string(kHead) + "swarm: {count: 10000000}\nmission: {goal: [12, 0, 1.2]}\n");
  ExpectRunAndValidateReject(in_range.file(), in_range.string() + ":3:16: swarm.count: ", "count-in-range");
}

TEST(HostileInput, MillionNodeAliasBomb) {
  // six levels of ten aliases each: 10^6 leaves once expanded
  std::string text = std::string(kHead) + "swarm: {count: 5}\nmission: {goal: [12, 0, 1.2]}\nname: &l0 lol\n";
  for (int level = 1; level <= 6; ++level) {
    text += "b" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]\n";
  }
  const Generated file("alias-bomb", text);
  ExpectRunAndValidateReject(file.file(), file.string() + ":6:10: ", "alias-bomb");
}

TEST(HostileInput, FiftyMegabytesOfRandomBytes) {
  std::mt19937_64 random(5);
  std::string text(50u << 20, '\0');
  for (char& c : text) c = static_cast<char>(random() & 0xff);
  text[0] = 'x';  // a printable first byte, so that the file is read past it
  const Generated file("random-bytes", text);
  ExpectRunAndValidateReject(file.file(), file.string() + ":", "random-bytes");
}

TEST(HostileInput, FiftyMegabytesOfPrintableGarbage) {
  std::mt19937_64 random(6);
  const std::string alphabet = " !\"#$%&'()*+,-./0123456789:;<=>?@ABCXYZ[\\]^_`abcxyz{|}~\n";
  std::string text(50u << 20, ' ');
  for (char& c : text) c = alphabet[random() % alphabet.size()];
  const Generated file("printable", text);
  ExpectRunAndValidateReject(file.file(), file.string() + ":", "printable");
}

TEST(HostileInput, FiftyMegabytesOfOpenBrackets) {
  // yaml-cpp would scan the whole flow collection first: minutes and gigabytes
  const Generated file("brackets", std::string(kHead) + "mission: " + std::string(50u << 20, '['));
  ExpectRunAndValidateReject(file.file(), file.string() + ":3:74: ", "brackets");
}

TEST(HostileInput, OversizedFileIsRefusedUnread) {
  const Generated file("oversized", std::string(kHead) + "name: " + std::string(65u << 20, 'a') + "\n");
  ExpectRunAndValidateReject(file.file(), file.string() + ":1:1: ", "oversized");
}

TEST(HostileInput, EmptyFile) {
  const Generated file("empty", "");
  ExpectRunAndValidateReject(file.file(), file.string() + ":1:1: ", "empty");
}

}  // namespace
}  // namespace triflock::test
