// The frame's journey for one CLI run: shade (or load), quantize, encode, display, write;
// each stage timed, or recorded as skipped with the reason.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "driver/frame.h"
#include "host/metrics/error_metrics.h"
#include "host/quantize/quantizer.h"
#include "host/shade/scene.h"
#include "sim/screen.h"

namespace phosphor::cli {

struct StageRecord {
  std::string name;
  bool ran = false;
  double milliseconds = 0.0;
  std::string note;  // why skipped, or what it did
};

struct PipelineInput {
  std::optional<shade::Scene> scene;  // shade this, or
  std::string image_path;             // load this image
  bool linear_image = false;
  std::string source_name;            // for the report
};

struct PipelineOptions {
  DisplaySpec display;
  std::string method = "ordered2";
  quantize::Options quantize;
  sim::ScreenOptions screen;
  bool physics = false;  // screen.png through the display's physical model (sim/screen_sequence.h)
  std::string out_dir = "out";
};

struct PipelineResult {
  std::vector<StageRecord> stages;
  std::vector<metrics::Figure> figures;
  quantize::InputStats input_stats;
  std::vector<std::string> files;
};

PipelineResult run_pipeline(const PipelineInput& input, const PipelineOptions& options);

// Fits an image to the display size by area-averaging / nearest sampling in linear light.
Frame<float> fit_to_display(const Frame<float>& image, int width, int height);

// An image file in linear light as the display takes it: luminance for a monochrome
// display; r, g, b for a colour display (a grey image then lights r = g = b).
Frame<float> load_for_display(const std::string& path, bool linear_input, const DisplaySpec& display);

// Checks the frame a method is given (NaN or infinity: Error(kInvalidInput)) and counts
// what lies outside the display's range: each channel against its own component's levels.
quantize::InputStats check_input_for_display(const Frame<float>& linear, const DisplaySpec& display);

// The method on the display: one channel against its levels, or each colour component's
// channel against its own LevelTable (quantize_channels). Input statistics go to `stats`.
LevelFrame quantize_for_display(const quantize::Method& method, const Frame<float>& linear,
                                const DisplaySpec& display, const quantize::Options& options,
                                quantize::InputStats* stats = nullptr);

}  // namespace phosphor::cli
