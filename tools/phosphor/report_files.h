// The three files of `phosphor report`: report.csv (one line per point), report.json (the
// same plus the display, the input and what was skipped) and report.svg (error against run
// time on a log time axis, the Pareto front marked, readable without the other two).
#pragma once

#include <string>

#include "tools/phosphor/report_runner.h"

namespace phosphor::cli::report {

std::string to_csv(const ReportResult& result);
std::string to_json(const ReportResult& result);
std::string to_svg(const ReportResult& result);

// How wide `text` (UTF-8) is drawn in the SVG's font at `font_size` px, erring wide: what
// the layout sizes itself by, so no label runs past its panel.
double estimated_text_width(const std::string& text, double font_size, bool bold = false);

// Writes report.csv, report.json and report.svg into `dir` (created and checked by
// run_files.h's prepare_out_dir, which a command calls before the work); returns
// the paths written.
std::vector<std::string> write_report_files(const ReportResult& result, const std::string& dir);

}  // namespace phosphor::cli::report
