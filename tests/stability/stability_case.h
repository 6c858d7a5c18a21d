// The stability suite as data: every stiff or extreme case is one Case with its expected
// outcome written out, and a run() that measures and says whether the outcome held. The
// GoogleTest binary asserts each case; `stability_test --table` prints the same cases as
// the markdown table in docs/accuracy.md, so the table is what the test measured.
#pragma once

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace phosphor::stability {

struct Outcome {
  bool pass = true;
  std::string result;  // what was measured, in words and numbers
};

struct Case {
  std::string id;           // GoogleTest name: letters, digits, underscores
  std::string what;         // the case, as the issue lists it
  std::string expectation;  // the asserted outcome, with its bound
  std::function<Outcome()> run;
};

// Each area of the code contributes its cases.
std::vector<Case> shading_cases();
std::vector<Case> quantizer_cases();
std::vector<Case> limit_cases();
std::vector<Case> storage_cases();

// Helpers shared by the case files.
inline std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Accumulates checks: the first failure is kept in the result text.
class Checker {
 public:
  void require(bool ok, const std::string& failure) {
    if (!ok && pass_) {
      pass_ = false;
      failure_ = failure;
    }
  }
  void note(const std::string& s) { notes_ += (notes_.empty() ? "" : "; ") + s; }
  Outcome outcome() const {
    return {pass_, pass_ ? notes_ : "FAILED: " + failure_ + (notes_.empty() ? "" : " (" + notes_ + ")")};
  }

 private:
  bool pass_ = true;
  std::string failure_;
  std::string notes_;
};

}  // namespace phosphor::stability
