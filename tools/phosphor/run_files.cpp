#include "tools/phosphor/run_files.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "driver/error.h"
#include "io/display_spec_json.h"

namespace phosphor::cli {

namespace fs = std::filesystem;

void prepare_out_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw Error(ErrorCode::kIo, "--out " + dir + ": cannot create the output folder (" +
                                    (ec ? ec.message() : "not a folder") +
                                    "); choose a writable folder with --out DIR");
  }
  // Probe before any work so a read-only folder fails fast.
  const fs::path probe = fs::path(dir) / ".phosphor-write-test";
  {
    std::ofstream f(probe);
    if (!f) {
      throw Error(ErrorCode::kIo, "--out " + dir +
                                      ": the folder is not writable; choose a writable folder with --out DIR");
    }
  }
  fs::remove(probe, ec);
}

nlohmann::json json_number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

nlohmann::json display_json(const DisplaySpec& d) {
  return {{"name", d.name},
          {"width", d.width},
          {"height", d.height},
          {"levels", d.level_count()},
          {"storage", to_string(d.storage)},
          {"spacing", to_string(d.levels.spacing())},
          {"bits_per_pixel", d.layout.bits_per_pixel},
          {"bit_order", to_string(d.layout.bit_order)},
          {"memory_order", to_string(d.layout.order)},
          {"level_intensity", d.levels.intensities()},
          {"spec", display_spec_to_json(d)}};
}

nlohmann::json figure_json(const metrics::Figure& f) {
  return {{"name", f.name}, {"value", json_number(f.value)}, {"viewing_condition", f.viewing_condition}};
}

nlohmann::json input_stats_json(const quantize::InputStats& s) {
  return {{"pixels_below_min_intensity", s.below_min},
          {"pixels_above_max_intensity", s.above_max},
          {"out_of_range_policy", "saturated to [I_0, I_{L-1}] and counted"}};
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw Error(ErrorCode::kIo, path + ": write failed; check that the folder is writable and not full");
}

}  // namespace phosphor::cli
