#include "tools/phosphor/display_figures.h"

#include "driver/error.h"

namespace phosphor::cli {

DisplayFigures::DisplayFigures(const Frame<float>& original, const DisplaySpec& display) : display_(display) {
  if (original.channels() != display.channels()) {
    throw Error(ErrorCode::kInvalidInput, "error figures: a frame of " + std::to_string(original.channels()) +
                                              " channels for " + display.name + ", which shows " +
                                              std::to_string(display.channels()));
  }
  for (int c = 0; c < display.channels(); ++c) {
    references_.emplace_back(display.is_colour() ? channel_plane(original, c) : original,
                             display.channel_levels(c), metrics::ViewingCondition{});
  }
}

std::vector<std::vector<metrics::Figure>> DisplayFigures::per_channel(const Frame<float>& shown) const {
  if (shown.channels() != display_.channels()) {
    throw Error(ErrorCode::kInvalidInput, "error figures: the shown light has " + std::to_string(shown.channels()) +
                                              " channels, the original " + std::to_string(display_.channels()));
  }
  if (!display_.is_colour()) return {references_.front().figures(shown)};
  std::vector<std::vector<metrics::Figure>> out;
  for (int c = 0; c < display_.channels(); ++c) out.push_back(references_[c].figures(channel_plane(shown, c)));
  return out;
}

std::vector<metrics::Figure> DisplayFigures::figures(const Frame<float>& shown) const {
  return component_figures(per_channel(shown), display_);
}

std::vector<metrics::Figure> component_figures(const std::vector<std::vector<metrics::Figure>>& per_channel,
                                               const DisplaySpec& display) {
  if (!display.is_colour()) return per_channel.empty() ? std::vector<metrics::Figure>{} : per_channel.front();
  std::vector<metrics::Figure> out;
  for (size_t c = 0; c < per_channel.size() && c < display.components.size(); ++c) {
    const std::string& name = display.components[c].name;
    for (metrics::Figure f : per_channel[c]) {
      f.name += "_" + name;
      f.viewing_condition += "; colour component " + name + " alone, linear light relative to its own peak";
      out.push_back(std::move(f));
    }
  }
  return out;
}

}  // namespace phosphor::cli
