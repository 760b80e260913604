// Every input of fuzz/regressions/<harness>/ (what a fuzzer once crashed on) and of
// fuzz/corpus/<harness>/ (the seeds) through the harness's entry point, in every build: the reader
// must return, ok or with an error message, and never throw. Under the sanitizer build a memory
// or undefined-behaviour error fails the test too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "fuzz_targets.h"

namespace rotorwake::fuzz {
namespace {

namespace fs = std::filesystem;

struct Harness {
  const char* name;
  Verdict (*entry)(std::span<const std::uint8_t>);
};

// gtest prints a parameter with this, not as its bytes.
void PrintTo(const Harness& harness, std::ostream* os) { *os << harness.name; }

const Harness kHarnesses[] = {{"case_loader", &FuzzCaseLoader},
                              {"table", &FuzzTable},
                              {"c81", &FuzzC81},
                              {"vtp", &FuzzVtp},
                              {"manifest", &FuzzManifest}};

std::vector<fs::path> FilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Replays every file of fuzz/<kind>/<harness>/; returns how many there were.
std::size_t Replay(const char* kind, const Harness& harness) {
  const fs::path dir = fs::path(ROTORWAKE_SOURCE_DIR) / "fuzz" / kind / harness.name;
  const std::vector<fs::path> files = FilesIn(dir);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<std::uint8_t> bytes = Bytes(file);
    Verdict verdict;
    EXPECT_NO_THROW(verdict = harness.entry(bytes));
    if (!verdict.ok) {
      EXPECT_FALSE(verdict.message.empty());
    }
  }
  return files.size();
}

class FuzzReplay : public testing::TestWithParam<Harness> {};

TEST_P(FuzzReplay, RegressionsReturnWithAVerdict) { Replay("regressions", GetParam()); }

TEST_P(FuzzReplay, SeedCorpusReturnsWithAVerdict) {
  EXPECT_GT(Replay("corpus", GetParam()), 0u) << "no seeds in fuzz/corpus/" << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(Harnesses, FuzzReplay, testing::ValuesIn(kHarnesses),
                         [](const testing::TestParamInfo<Harness>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace rotorwake::fuzz
