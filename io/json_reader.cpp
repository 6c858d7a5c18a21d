#include "io/json_reader.h"

#include <cmath>

namespace phosphor {

namespace {
std::string got(const nlohmann::json& j) { return std::string(", got ") + j.type_name(); }
}  // namespace

nlohmann::json JsonReader::parse(const std::string& text) const {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(ErrorCode::kInvalidInput,
                source_ + ": not valid JSON at byte " + std::to_string(e.byte) + " (" + e.what() + ")");
  } catch (const json::exception& e) {
    // Not a syntax error but still unusable: a number past the double range (1e999) is
    // out_of_range.406 (found by fuzz/display_spec_fuzzer).
    throw Error(ErrorCode::kInvalidInput, source_ + ": cannot read the JSON: " + e.what() +
                                              "; numbers must fit a double (|x| < 1.8e308)");
  }
}

void JsonReader::bad(const std::string& path, const std::string& what, const std::string& fix) const {
  throw Error(ErrorCode::kInvalidInput,
              source_ + ": " + path + ": " + what + (fix.empty() ? "" : "; fix: " + fix));
}

void JsonReader::check_keys(const json& j, const std::string& path,
                            std::initializer_list<const char*> keys) const {
  if (!j.is_object()) bad(path, "expected an object" + got(j), "write {\"key\": value, ...}");
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* k : keys) known = known || it.key() == k;
    if (!known) {
      std::string list;
      for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
      bad(path + "." + it.key(), "unknown key; known keys here: " + list, "remove it or correct its spelling");
    }
  }
}

double JsonReader::number(const json& j, const std::string& path) const {
  if (!j.is_number()) bad(path, "expected a number" + got(j), "write a plain number, e.g. 0.5");
  const double v = j.get<double>();
  if (!std::isfinite(v)) bad(path, "must be a finite number");
  return v;
}

int JsonReader::integer(const json& j, const std::string& path, long long lo, long long hi) const {
  if (!j.is_number_integer()) {
    bad(path, "expected an integer (a whole number)" + got(j), "write a whole number without quotes or a fraction");
  }
  // Read as unsigned first when it is one, so 2^63 and above is not wrapped negative.
  const bool huge = j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(hi);
  const long long v = huge ? hi + 1 : j.get<long long>();
  if (huge || v < lo || v > hi) {
    bad(path, (huge ? std::to_string(j.get<unsigned long long>()) : std::to_string(v)) + " is outside " +
                  std::to_string(lo) + ".." + std::to_string(hi),
        "use a value in that range");
  }
  return static_cast<int>(v);
}

std::string JsonReader::string(const json& j, const std::string& path) const {
  if (!j.is_string()) bad(path, "expected a string" + got(j), "write the value in double quotes");
  return j.get<std::string>();
}

bool JsonReader::boolean(const json& j, const std::string& path) const {
  if (!j.is_boolean()) bad(path, "expected true or false" + got(j));
  return j.get<bool>();
}

const nlohmann::json& JsonReader::array(const json& j, const char* key, const std::string& path,
                                        size_t limit) const {
  const json& a = j[key];
  const std::string p = path + "." + key;
  if (!a.is_array()) bad(p, "expected an array" + got(a), "write [value, ...]");
  if (a.size() > limit) {
    bad(p, "holds " + std::to_string(a.size()) + " entries; the limit is " + std::to_string(limit));
  }
  return a;
}

void JsonReader::opt(const json& j, const char* key, const std::string& path, double& out) const {
  if (j.contains(key)) out = number(j[key], path + "." + key);
}

void JsonReader::opt(const json& j, const char* key, const std::string& path, int& out) const {
  if (j.contains(key)) out = integer(j[key], path + "." + key);
}

}  // namespace phosphor
