// Replays every seed (fuzz/corpus/TARGET) and every past finding (fuzz/regressions/TARGET)
// through the fuzz targets' bodies with the normal build: a crash found once stays a test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/targets.h"

namespace phosphor::fuzz {

// Test names and failure messages show the target's name, not its bytes.
void PrintTo(const Target& t, std::ostream* os) { *os << t.name; }

namespace {

namespace fs = std::filesystem;

fs::path source_dir() {
  const char* dir = std::getenv("PHOSPHOR_SOURCE_DIR");
  return dir ? fs::path(dir) : fs::path(PHOSPHOR_SOURCE_DIR_DEFAULT);
}

class FuzzReplay : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzReplay, SeedsAndPastFindingsAreHandled) {
  const Target& t = GetParam();
  size_t replayed = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = source_dir() / "fuzz" / kind / t.name;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      bool ok = false;
      EXPECT_NO_THROW(ok = t.run(bytes.data(), bytes.size())) << entry.path();
      EXPECT_TRUE(ok) << entry.path() << " broke an output invariant";
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0u) << "target " << t.name << " has no seed corpus";
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(targets()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace phosphor::fuzz
