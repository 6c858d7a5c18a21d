// JsonReader: reads typed values out of a parsed JSON document and reports every bad value
// as "<source>: <JSON path>: <what is wrong>; fix: <what to write instead>", the one error
// shape of every JSON input (display specs, scenes).
#pragma once

#include <initializer_list>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "driver/error.h"

namespace phosphor {

class JsonReader {
 public:
  using json = nlohmann::json;

  // `source` names the input (a file path) at the start of every error.
  explicit JsonReader(std::string source) : source_(std::move(source)) {}
  const std::string& source() const { return source_; }

  // Parses `text`; a syntax error names the byte offset.
  json parse(const std::string& text) const;

  // Throws Error(kInvalidInput) "<source>: <path>: <what>" (+ "; fix: <fix>" when given).
  [[noreturn]] void bad(const std::string& path, const std::string& what, const std::string& fix = {}) const;

  // `j` must be an object whose keys are all in `keys`.
  void check_keys(const json& j, const std::string& path, std::initializer_list<const char*> keys) const;

  double number(const json& j, const std::string& path) const;  // finite
  int integer(const json& j, const std::string& path, long long lo = -2147483647LL,
              long long hi = 2147483647LL) const;
  std::string string(const json& j, const std::string& path) const;
  bool boolean(const json& j, const std::string& path) const;
  // j[key] as an array of at most `limit` entries.
  const json& array(const json& j, const char* key, const std::string& path, size_t limit) const;

  // A string that must be one of the option names.
  template <typename Enum>
  Enum choice(const json& j, const std::string& path,
              std::initializer_list<std::pair<const char*, Enum>> options) const {
    const std::string s = string(j, path);
    std::string list;
    for (const auto& [name, value] : options) {
      if (s == name) return value;
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    bad(path, "'" + s + "' is not one of " + list, "use one of those names");
  }

  // Optional members: `out` keeps its value when `key` is absent.
  void opt(const json& j, const char* key, const std::string& path, double& out) const;
  void opt(const json& j, const char* key, const std::string& path, int& out) const;

  // Runs `read`; an Error it throws that does not yet name this source is re-thrown naming
  // `path` (for helpers outside the reader, such as preset lookup or table validation).
  template <typename F>
  auto at(const std::string& path, F&& read) const -> decltype(read()) {
    try {
      return read();
    } catch (const Error& e) {
      const std::string m = e.what();
      if (m.rfind(source_, 0) == 0) throw;
      bad(path, m);
    }
  }

 private:
  std::string source_;
};

}  // namespace phosphor
