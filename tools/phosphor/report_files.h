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

// Creates `dir` if missing and checks it is writable, so a bad --out fails before any work.
void prepare_report_dir(const std::string& dir);

// Writes report.csv, report.json and report.svg into `dir` (created if missing); returns
// the paths written.
std::vector<std::string> write_report_files(const ReportResult& result, const std::string& dir);

}  // namespace phosphor::cli::report
