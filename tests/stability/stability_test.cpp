// The stability suite's entry point: GoogleTest over every case, or with --table the
// markdown table of case, expectation and measured result (docs/accuracy.md).
#include <gtest/gtest.h>

#include <cstring>

#include "tests/stability/stability_case.h"

namespace phosphor::stability {

std::vector<Case> all_cases() {
  std::vector<Case> all;
  for (auto&& part : {shading_cases(), quantizer_cases(), storage_cases(), limit_cases()}) {
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.id; }

namespace {

class Stability : public ::testing::TestWithParam<Case> {};

TEST_P(Stability, ExpectedOutcomeHolds) {
  const Case& c = GetParam();
  const Outcome o = c.run();
  EXPECT_TRUE(o.pass) << c.what << "\n  expected: " << c.expectation << "\n  measured: " << o.result;
}

INSTANTIATE_TEST_SUITE_P(Cases, Stability, ::testing::ValuesIn(all_cases()),
                         [](const auto& param_info) { return param_info.param.id; });

std::string cell(std::string s) {
  for (size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
  return s;
}

int print_table() {
  int failures = 0;
  std::printf("| case | expectation | result |\n|---|---|---|\n");
  for (const Case& c : all_cases()) {
    const Outcome o = c.run();
    failures += !o.pass;
    std::printf("| %s | %s | %s%s |\n", cell(c.what).c_str(), cell(c.expectation).c_str(),
                o.pass ? "pass: " : "", cell(o.result).c_str());
    std::fflush(stdout);
  }
  return failures ? 1 : 0;
}

}  // namespace
}  // namespace phosphor::stability

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--table") == 0) return phosphor::stability::print_table();
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
