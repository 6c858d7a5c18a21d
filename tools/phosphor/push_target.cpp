#include "tools/phosphor/push_target.h"

#include <algorithm>

#include "driver/error.h"

namespace phosphor::cli {

namespace {
std::vector<PushScheme>& registry() {
  static std::vector<PushScheme> schemes;
  return schemes;
}
}  // namespace

PushSchemeRegistrar::PushSchemeRegistrar(PushScheme scheme) {
  registry().push_back(std::move(scheme));
  std::sort(registry().begin(), registry().end(),
            [](const PushScheme& a, const PushScheme& b) { return a.scheme < b.scheme; });
}

const std::vector<PushScheme>& push_schemes() { return registry(); }

PushTarget open_push_target(const std::string& to, const std::optional<DisplaySpec>& display) {
  const size_t colon = to.find(':');
  const std::string scheme = to.substr(0, colon);
  for (const PushScheme& s : push_schemes()) {
    if (s.scheme != scheme) continue;
    PushTargetRequest request;
    request.rest = colon == std::string::npos ? "" : to.substr(colon + 1);
    request.display = display;
    return s.open(request);
  }
  std::string known;
  for (const PushScheme& s : push_schemes()) known += "\n  " + s.usage;
  throw Error(ErrorCode::kInvalidInput, "--to " + to + ": unknown target '" + scheme + "'; targets:" + known);
}

}  // namespace phosphor::cli
