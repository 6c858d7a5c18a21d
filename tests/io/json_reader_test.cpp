#include "io/json_reader.h"

#include <gtest/gtest.h>

namespace phosphor {
namespace {

using nlohmann::json;

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
    return e.what();
  }
  return "(no error)";
}

TEST(JsonReader, ErrorsNameTheSourceThePathAndTheFix) {
  const JsonReader r("in.json");
  const json j = r.parse(R"({"n": "3", "k": 2.5, "big": 99, "s": 1, "b": 0, "o": [1]})");
  EXPECT_EQ(error_of([&] { r.number(j["n"], "$.n"); }),
            "in.json: $.n: expected a number, got string; fix: write a plain number, e.g. 0.5");
  EXPECT_EQ(error_of([&] { r.integer(j["k"], "$.k"); }),
            "in.json: $.k: expected an integer (a whole number), got number; fix: write a whole number "
            "without quotes or a fraction");
  EXPECT_EQ(error_of([&] { r.integer(j["big"], "$.big", 1, 10); }),
            "in.json: $.big: 99 is outside 1..10; fix: use a value in that range");
  EXPECT_EQ(error_of([&] { r.string(j["s"], "$.s"); }),
            "in.json: $.s: expected a string, got number; fix: write the value in double quotes");
  EXPECT_EQ(error_of([&] { r.boolean(j["b"], "$.b"); }), "in.json: $.b: expected true or false, got number");
  EXPECT_EQ(error_of([&] { r.check_keys(j["o"], "$.o", {"a"}); }),
            "in.json: $.o: expected an object, got array; fix: write {\"key\": value, ...}");
  EXPECT_EQ(error_of([&] { r.check_keys(j, "$", {"n", "k"}); }),
            "in.json: $.b: unknown key; known keys here: n, k; fix: remove it or correct its spelling");
  EXPECT_EQ(error_of([&] { r.array(j, "o", "$", 0); }), "in.json: $.o: holds 1 entries; the limit is 0");
}

TEST(JsonReader, ReadsGoodValuesAndKeepsAbsentOptionals) {
  const JsonReader r("in.json");
  const json j = r.parse(R"({"x": 0.25, "i": -7, "name": "a", "on": true, "mode": "fast"})");
  double x = 1.0, missing = 9.0;
  int i = 0;
  r.opt(j, "x", "$", x);
  r.opt(j, "absent", "$", missing);
  r.opt(j, "i", "$", i);
  EXPECT_EQ(x, 0.25);
  EXPECT_EQ(missing, 9.0);
  EXPECT_EQ(i, -7);
  EXPECT_EQ(r.string(j["name"], "$.name"), "a");
  EXPECT_TRUE(r.boolean(j["on"], "$.on"));
  enum class Mode { kSlow, kFast };
  EXPECT_EQ(r.choice<Mode>(j["mode"], "$.mode", {{"slow", Mode::kSlow}, {"fast", Mode::kFast}}), Mode::kFast);
  EXPECT_EQ(error_of([&] { r.choice<Mode>(j["name"], "$.name", {{"slow", Mode::kSlow}}); }),
            "in.json: $.name: 'a' is not one of slow; fix: use one of those names");
}

TEST(JsonReader, HugeIntegersAreOutOfRangeNotWrapped) {
  const JsonReader r("in.json");
  const json j = r.parse(R"({"u": 18446744073709551615, "neg": -9223372036854775808})");
  EXPECT_NE(error_of([&] { r.integer(j["u"], "$.u", 0, 100); }).find("18446744073709551615 is outside 0..100"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.integer(j["neg"], "$.neg"); }).find("is outside"), std::string::npos);
}

TEST(JsonReader, ParseErrorsNameTheByteAndOtherErrorsGainThePath) {
  const JsonReader r("in.json");
  EXPECT_NE(error_of([&] { r.parse("{\"a\": }"); }).find("in.json: not valid JSON at byte 7"), std::string::npos);
  EXPECT_NE(error_of([&] { r.parse("[1e999]"); }).find("numbers must fit a double"), std::string::npos);
  // An error from outside the reader gets the path; one that already names the source is kept.
  EXPECT_EQ(error_of([&] { r.at("$.base", [] { throw Error(ErrorCode::kNotFound, "no such preset"); }); }),
            "in.json: $.base: no such preset");
  EXPECT_EQ(error_of([&] { r.at("$.base", [&] { r.bad("$.base.x", "inner"); }); }), "in.json: $.base.x: inner");
  EXPECT_EQ(r.at("$.v", [] { return 5; }), 5);
}

}  // namespace
}  // namespace phosphor
