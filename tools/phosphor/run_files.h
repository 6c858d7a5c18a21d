// What every command that writes a run's files shares: the output folder checked before any
// work, the report.json pieces both `phosphor demo|quantize` (pipeline.h) and
// `phosphor report` (report_files.h) print the same way, and the one way to write a file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "driver/display_spec.h"
#include "host/metrics/error_metrics.h"
#include "host/quantize/quantizer.h"

namespace phosphor::cli {

// Creates `dir` if missing and checks it is writable, so a bad --out fails before any work
// (losing nothing); throws Error(kIo) naming --out and the fix.
void prepare_out_dir(const std::string& dir);

// A double for JSON: finite values as numbers, NaN and ±infinity as "nan", "inf", "-inf"
// (JSON has no spelling for them).
nlohmann::json json_number(double v);

// The display a run was made for: geometry, levels with their intensities, storage, layout
// and the whole spec (display_spec_json.h), as report.json carries it.
nlohmann::json display_json(const DisplaySpec& display);

// {"name", "value", "viewing_condition"} of one error figure.
nlohmann::json figure_json(const metrics::Figure& figure);

// What input checking counted, and the policy applied to it.
nlohmann::json input_stats_json(const quantize::InputStats& stats);

// Writes `text` to `path` (replacing it); throws Error(kIo) naming the file on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace phosphor::cli
