// The error figures of what a display shows against the frame it was given, all in linear
// light: host/metrics' four figures for a monochrome display; for a colour display the same
// four for each component on its own (named e.g. hvs_psnr_db_r), channel c of the original
// against channel c of the shown light, saturated to that component's levels. `quantize`,
// `demo` and `render` report these; `report` reports them for every method.
#pragma once

#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "driver/frame.h"
#include "host/metrics/error_metrics.h"

namespace phosphor::cli {

// Channel c of an interleaved frame, as a one-channel frame.
template <typename T>
Frame<T> channel_plane(const Frame<T>& f, int c) {
  Frame<T> plane(f.width(), f.height(), 1);
  for (size_t i = 0; i < plane.samples().size(); ++i) plane.samples()[i] = f.samples()[i * f.channels() + c];
  return plane;
}

// The original's share of the work (saturating, filtering) is done once here, so that one
// reference serves every method shown against the same frame.
class DisplayFigures {
 public:
  // `original`: linear light with display.channels() channels (Error(kInvalidInput) if not).
  DisplayFigures(const Frame<float>& original, const DisplaySpec& display);

  // `shown`: the display's light, the original's size and channels. Monochrome:
  // hvs_psnr_db, gaussian_psnr_db, tone_bias, ssim_hvs; colour: those four for r, then g,
  // then b, named by component_figures().
  std::vector<metrics::Figure> figures(const Frame<float>& shown) const;
  // The same four per channel, not yet named for their component (one list on a
  // monochrome display).
  std::vector<std::vector<metrics::Figure>> per_channel(const Frame<float>& shown) const;

 private:
  DisplaySpec display_;
  std::vector<metrics::FigureReference> references_;  // one per channel
};

// Figures computed per channel, as one list: unchanged on a monochrome display; on a colour
// display each name gets its component's suffix (psnr → psnr_r) and each viewing condition
// says the component was measured alone, relative to its own peak.
std::vector<metrics::Figure> component_figures(const std::vector<std::vector<metrics::Figure>>& per_channel,
                                               const DisplaySpec& display);

}  // namespace phosphor::cli
