#include "tools/phosphor/report_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "driver/error.h"
#include "tools/phosphor/run_files.h"

namespace phosphor::cli::report {

namespace fs = std::filesystem;

namespace {

std::string number(double v, int precision = 6) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// "64" on a monochrome display, "32/64/32" (r/g/b) on a colour one, "" for shading rows.
std::string levels_text(const std::vector<int>& levels) {
  std::string s;
  for (int l : levels) s += (s.empty() ? "" : "/") + std::to_string(l);
  return s;
}

std::string settings_text(const Variant& v) {
  std::string s;
  for (const Setting& p : v.settings) s += (s.empty() ? "" : ";") + p.name + "=" + p.value;
  return s;
}

// Every figure name in first-seen order, with the viewing condition it was computed under.
std::vector<std::pair<std::string, std::string>> figure_columns(const ReportResult& r) {
  std::vector<std::pair<std::string, std::string>> cols;
  for (const Row& row : r.rows) {
    for (const auto& f : row.figures) {
      if (std::none_of(cols.begin(), cols.end(), [&](const auto& c) { return c.first == f.name; })) {
        cols.emplace_back(f.name, f.viewing_condition);
      }
    }
  }
  return cols;
}

const metrics::Figure* find_figure(const Row& row, const std::string& name) {
  for (const auto& f : row.figures) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string time_label(double ms) {
  if (ms >= 1000.0) return number(ms / 1000.0, 3) + " s";
  if (ms >= 1.0) return number(ms, 3) + " ms";
  return number(ms * 1000.0, 3) + " µs";
}

}  // namespace

std::string to_csv(const ReportResult& r) {
  const auto cols = figure_columns(r);
  std::ostringstream out;
  out << "stage,method,parameters,levels,width,height";
  for (const auto& [name, cond] : cols) out << "," << name << "," << name << "_viewing_condition";
  out << ",time_median_ms,time_min_ms,time_max_ms,time_mad_ms,runs,mpx_per_s,threads,pareto\n";
  for (const Row& row : r.rows) {
    out << row.variant.stage << "," << csv_field(row.variant.method) << ","
        << csv_field(settings_text(row.variant)) << "," << levels_text(row.levels) << "," << r.width << ","
        << r.height;
    for (const auto& col : cols) {
      const metrics::Figure* f = find_figure(row, col.first);
      out << "," << (f ? number(f->value, 8) : "") << "," << csv_field(f ? f->viewing_condition : "");
    }
    out << "," << number(row.timing.median_ms) << "," << number(row.timing.min_ms) << ","
        << number(row.timing.max_ms) << "," << number(row.timing.mad_ms) << ","
        << row.timing.milliseconds.size() << "," << number(row.megapixels_per_second) << ","
        << row.threads << "," << (row.pareto ? "yes" : "no") << "\n";
  }
  return out.str();
}

std::string to_json(const ReportResult& r) {
  using nlohmann::json;
  json j;
  j["display"] = display_json(r.display);
  j["source"] = r.source;
  j["frame"] = {{"width", r.width}, {"height", r.height}};
  j["input"] = input_stats_json(r.input_stats);
  j["repeats"] = r.repeats;
  j["threads"] = r.threads;
  j["cpu"] = r.cpu;
  j["timing"] = "compute only: the method's call, measured with a steady clock, each run on the same input";
  j["primary_figure"] = {{"name", r.primary_figure},
                         {"better", r.primary_higher_is_better ? "higher" : "lower"}};
  j["preparation"] = json::array();
  for (const StageRecord& s : r.preparation) {
    j["preparation"].push_back({{"name", s.name}, {"milliseconds", s.milliseconds}, {"note", s.note}});
  }
  j["rows"] = json::array();
  for (const Row& row : r.rows) {
    json jr;
    jr["stage"] = row.variant.stage;
    jr["method"] = row.variant.method;
    jr["parameters"] = json::object();
    for (const Setting& s : row.variant.settings) jr["parameters"][s.name] = s.value;
    // Shading rows are not quantized. A colour display's rows say "32/64/32" as the CSV
    // does, and each component's count by name.
    if (row.levels.size() == 1) jr["levels"] = row.levels.front();
    if (row.levels.size() > 1) {
      jr["levels"] = levels_text(row.levels);
      for (size_t c = 0; c < row.levels.size() && c < r.display.components.size(); ++c) {
        jr["component_levels"][r.display.components[c].name] = row.levels[c];
      }
    }
    jr["errors"] = json::array();
    for (const auto& f : row.figures) jr["errors"].push_back(figure_json(f));
    jr["time_ms"] = {{"median", row.timing.median_ms},
                     {"min", row.timing.min_ms},
                     {"max", row.timing.max_ms},
                     {"mad", row.timing.mad_ms},
                     {"runs", row.timing.milliseconds}};
    jr["mpx_per_s"] = row.megapixels_per_second;
    jr["threads"] = row.threads;
    jr["pareto"] = row.pareto;
    if (!row.note.empty()) jr["note"] = row.note;
    j["rows"].push_back(jr);
  }
  j["skipped"] = json::array();
  for (const Skipped& s : r.skipped) j["skipped"].push_back({{"what", s.what}, {"why", s.why}});
  return j.dump(2) + "\n";
}

namespace {

constexpr double kWidth = 960, kPanelHeight = 620, kPlotHeight = 460;
constexpr double kLeft = 80, kRight = 250;

// One error-against-time plot of the rows of `stage` that carry `figure`, its plot area
// starting at `kTop`: points with spread bars and labels, curves through the values of each
// knob, the Pareto front as a staircase, and a legend listing the front.
void svg_panel(std::ostringstream& s, const ReportResult& r, const std::string& stage, const std::string& knob,
               const std::string& figure, bool higher_is_better, double top, const std::string& heading) {
  const double kTop = top, plot_w = kWidth - kLeft - kRight, plot_h = kPlotHeight;

  struct Point {
    const Row* row;
    double t, t_lo, t_hi, v;
    bool infinite;
  };
  std::vector<Point> pts;
  std::vector<std::string> conditions;  // distinct, in row order (shading knobs each name their reference)
  for (const Row& row : r.rows) {
    if (row.variant.stage != stage) continue;
    if (!knob.empty() && (row.variant.settings.empty() || row.variant.settings.front().name != knob)) continue;
    const metrics::Figure* f = find_figure(row, figure);
    if (!f || std::isnan(f->value) || !(row.timing.median_ms > 0)) continue;
    if (std::find(conditions.begin(), conditions.end(), f->viewing_condition) == conditions.end()) {
      conditions.push_back(f->viewing_condition);
    }
    pts.push_back({&row, row.timing.median_ms, std::max(row.timing.min_ms, 1e-6),
                   std::max(row.timing.max_ms, 1e-6), f->value, std::isinf(f->value)});
  }

  // Axes: decades of time; a padded linear range of the figure.
  double t_min = 1.0, t_max = 10.0, v_min = 0.0, v_max = 1.0;
  if (!pts.empty()) {
    t_min = std::numeric_limits<double>::max();
    t_max = 0;
    v_min = std::numeric_limits<double>::max();
    v_max = std::numeric_limits<double>::lowest();
    for (const Point& p : pts) {
      t_min = std::min(t_min, p.t_lo);
      t_max = std::max(t_max, p.t_hi);
      if (!p.infinite) {
        v_min = std::min(v_min, p.v);
        v_max = std::max(v_max, p.v);
      }
    }
    if (v_min > v_max) v_min = 0, v_max = 1;
  }
  const double d_lo = std::floor(std::log10(t_min)), d_hi = std::max(d_lo + 1, std::ceil(std::log10(t_max)));
  double span = v_max - v_min;
  if (span <= 0) span = std::max(1e-3, std::abs(v_max) * 0.1);
  double step = std::pow(10.0, std::floor(std::log10(span / 4)));
  for (double m : {2.0, 5.0, 10.0}) {
    if (span / step > 8) step = std::pow(10.0, std::floor(std::log10(span / 4))) * m;
  }
  const double y_lo = std::floor((v_min - 0.08 * span) / step) * step;
  const double y_hi = std::ceil((v_max + 0.08 * span) / step) * step;
  auto X = [&](double t) { return kLeft + plot_w * (std::log10(t) - d_lo) / (d_hi - d_lo); };
  auto Y = [&](double v, bool inf) {
    if (inf) return kTop + 4.0;
    return kTop + plot_h * (1.0 - (v - y_lo) / (y_hi - y_lo));
  };

  s << "<text x=\"" << kLeft << "\" y=\"" << kTop - 36 << "\" font-weight=\"bold\">" << xml_escape(heading)
    << "</text>\n";
  for (size_t i = 0; i < std::max<size_t>(conditions.size(), 1) && i < 2; ++i) {
    s << "<text x=\"" << kLeft << "\" y=\"" << kTop - 21 + 14.0 * static_cast<double>(i)
      << "\" fill=\"#444\" font-size=\"11\">";
    if (i == 0) s << xml_escape(figure) << " (" << (higher_is_better ? "higher" : "lower") << " is better), viewing condition: ";
    s << xml_escape(conditions.empty() ? std::string("no point") : conditions[i])
      << (i == 1 && conditions.size() > 2 ? " …" : "") << "</text>\n";
  }

  // Grid and axes.
  s << "<g stroke=\"#ddd\" stroke-width=\"1\">\n";
  for (double e = d_lo; e <= d_hi + 1e-9; e += 1) {
    s << "<line x1=\"" << X(std::pow(10, e)) << "\" y1=\"" << kTop << "\" x2=\"" << X(std::pow(10, e))
      << "\" y2=\"" << kTop + plot_h << "\"/>\n";
    for (int m = 2; m <= 9 && e < d_hi; ++m) {
      const double x = X(m * std::pow(10, e));
      s << "<line x1=\"" << x << "\" y1=\"" << kTop + plot_h - 5 << "\" x2=\"" << x << "\" y2=\""
        << kTop + plot_h << "\" stroke=\"#999\"/>\n";
    }
  }
  for (double v = y_lo; v <= y_hi + step * 1e-6; v += step) {
    s << "<line x1=\"" << kLeft << "\" y1=\"" << Y(v, false) << "\" x2=\"" << kLeft + plot_w
      << "\" y2=\"" << Y(v, false) << "\"/>\n";
  }
  s << "</g>\n";
  s << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plot_w << "\" height=\"" << plot_h
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double e = d_lo; e <= d_hi + 1e-9; e += 1) {
    s << "<text x=\"" << X(std::pow(10, e)) << "\" y=\"" << kTop + plot_h + 18
      << "\" text-anchor=\"middle\">" << time_label(std::pow(10, e)) << "</text>\n";
  }
  for (double v = y_lo; v <= y_hi + step * 1e-6; v += step) {
    s << "<text x=\"" << kLeft - 6 << "\" y=\"" << Y(v, false) + 4 << "\" text-anchor=\"end\">"
      << number(std::abs(v) < step * 1e-6 ? 0.0 : v, 4) << "</text>\n";
  }
  s << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << kTop + plot_h + 36
    << "\" text-anchor=\"middle\">median run time per frame (log scale); bars: fastest to slowest run</text>\n";
  s << "<text transform=\"translate(20," << kTop + plot_h / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << xml_escape(figure) << (higher_is_better ? " (better ↑)" : " (better ↓)")
    << "</text>\n";

  // Each knob's values joined in order, so a setting reads as a curve.
  std::vector<std::string> knobs;
  for (const Point& p : pts) {
    if (p.row->variant.settings.empty()) continue;
    const std::string key = p.row->variant.method + " " + p.row->variant.settings.front().name;
    if (std::find(knobs.begin(), knobs.end(), key) == knobs.end()) knobs.push_back(key);
  }
  for (const std::string& key : knobs) {
    std::vector<const Point*> curve;
    for (const Point& p : pts) {
      if (!p.row->variant.settings.empty() &&
          p.row->variant.method + " " + p.row->variant.settings.front().name == key) {
        curve.push_back(&p);
      }
    }
    if (curve.size() < 2) continue;
    s << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.2\" points=\"";
    for (const Point* p : curve) s << X(p->t) << "," << Y(p->v, p->infinite) << " ";
    s << "\"><title>" << xml_escape(key) << "</title></polyline>\n";
  }

  // The Pareto front as a staircase: from each front point to the next faster-but-worse one.
  std::vector<const Point*> front;
  for (const Point& p : pts) {
    if (p.row->pareto) front.push_back(&p);
  }
  std::sort(front.begin(), front.end(), [](const Point* a, const Point* b) { return a->t < b->t; });
  if (front.size() > 1) {
    s << "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\" stroke-dasharray=\"5,3\" points=\"";
    for (size_t i = 0; i < front.size(); ++i) {
      if (i > 0) s << X(front[i]->t) << "," << Y(front[i - 1]->v, front[i - 1]->infinite) << " ";
      s << X(front[i]->t) << "," << Y(front[i]->v, front[i]->infinite) << " ";
    }
    s << "\"/>\n";
  }

  // Points, spread bars and labels; labels move down or up until they overlap no other.
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> boxes;
  for (const Point& p : pts) boxes.push_back({X(p.t) - 5, Y(p.v, p.infinite) - 5, X(p.t) + 5, Y(p.v, p.infinite) + 5});
  auto overlaps = [&](const Box& b) {
    for (const Box& o : boxes) {
      if (b.x0 < o.x1 && b.x1 > o.x0 && b.y0 < o.y1 && b.y1 > o.y0) return true;
    }
    return false;
  };
  for (const Point& p : pts) {
    const double x = X(p.t), y = Y(p.v, p.infinite);
    const char* colour = p.row->pareto ? "#d62728" : "#555";
    s << "<line x1=\"" << X(p.t_lo) << "\" y1=\"" << y << "\" x2=\"" << X(p.t_hi) << "\" y2=\"" << y
      << "\" stroke=\"" << colour << "\" stroke-width=\"1\"/>\n";
    s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4.5\" fill=\""
      << (p.row->pareto ? "#d62728" : "white") << "\" stroke=\"" << colour << "\" stroke-width=\"1.5\">"
      << "<title>" << xml_escape(p.row->variant.label()) << ": " << number(p.v, 5) << ", "
      << time_label(p.t) << "</title></circle>\n";
    const std::string text = p.row->variant.label() + (p.infinite ? " (∞: exact)" : "");
    const double w = 6.6 * static_cast<double>(text.size());
    Box b{};
    bool placed = false;
    for (int attempt = 0; attempt < 24 && !placed; ++attempt) {
      const double dy = (attempt % 2 ? -1 : 1) * 13.0 * ((attempt + 1) / 2);
      for (int side = 0; side < 2 && !placed; ++side) {
        const double x0 = side == 0 ? x + 8 : x - 8 - w;
        b = {x0, y + dy - 9, x0 + w, y + dy + 4};
        if (b.x1 > kWidth - 4 || b.x0 < kLeft + 2) continue;
        placed = !overlaps(b);
      }
    }
    if (!placed) b = {x + 8, y - 9, x + 8 + w, y + 4};
    boxes.push_back(b);
    if (std::abs(b.y1 - 4 - y) > 6 || b.x0 < x) {
      s << "<line x1=\"" << x << "\" y1=\"" << y << "\" x2=\"" << (b.x0 < x ? b.x1 : b.x0) << "\" y2=\""
        << b.y1 - 8 << "\" stroke=\"#bbb\"/>\n";
    }
    s << "<text x=\"" << b.x0 << "\" y=\"" << b.y1 - 3 << "\" fill=\"" << colour << "\">"
      << xml_escape(text) << "</text>\n";
  }
  if (pts.empty()) {
    s << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << kTop + plot_h / 2
      << "\" text-anchor=\"middle\">no point has a finite " << xml_escape(figure) << "</text>\n";
  }

  // Legend, right of the plot.
  const double lx = kLeft + plot_w + 16;
  double ly = kTop + 10;
  s << "<circle cx=\"" << lx + 5 << "\" cy=\"" << ly << "\" r=\"4.5\" fill=\"#d62728\" stroke=\"#d62728\"/>"
    << "<text x=\"" << lx + 16 << "\" y=\"" << ly + 4 << "\">Pareto front: nothing is</text>\n"
    << "<text x=\"" << lx + 16 << "\" y=\"" << ly + 19 << "\">both faster and better</text>\n";
  ly += 40;
  s << "<circle cx=\"" << lx + 5 << "\" cy=\"" << ly << "\" r=\"4.5\" fill=\"white\" stroke=\"#555\" stroke-width=\"1.5\"/>"
    << "<text x=\"" << lx + 16 << "\" y=\"" << ly + 4 << "\">dominated by a front point</text>\n";
  if (!knobs.empty()) {
    ly += 22;
    s << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 12 << "\" y2=\"" << ly
      << "\" stroke=\"#1f77b4\" stroke-width=\"1.2\"/>"
      << "<text x=\"" << lx + 16 << "\" y=\"" << ly + 4 << "\">one setting, its values in order</text>\n";
  }
  ly += 28;
  s << "<text x=\"" << lx << "\" y=\"" << ly << "\" font-weight=\"bold\">front, fastest first</text>\n";
  for (const Point* p : front) {
    ly += 16;
    if (ly > kTop + plot_h) break;
    s << "<text x=\"" << lx << "\" y=\"" << ly << "\" font-size=\"11\">" << xml_escape(p->row->variant.label())
      << ": " << number(p->v, 4) << ", " << time_label(p->t) << "</text>\n";
  }
}

}  // namespace

std::string to_svg(const ReportResult& r) {
  // One panel for the quantizer methods, one per shading knob (each has its own reference).
  std::vector<std::string> shade_knobs;
  for (const Row& row : r.rows) {
    if (row.variant.stage != "shade" || row.variant.settings.empty() || !find_figure(row, kShadeFigure)) continue;
    const std::string& k = row.variant.settings.front().name;
    if (std::find(shade_knobs.begin(), shade_knobs.end(), k) == shade_knobs.end()) shade_knobs.push_back(k);
  }
  const double height = kPanelHeight + static_cast<double>(shade_knobs.size()) * (kPanelHeight - 40);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << kWidth << " " << height
    << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const DisplaySpec& d = r.display;
  s << "<text x=\"" << kLeft << "\" y=\"24\" font-size=\"16\" font-weight=\"bold\">Error against run time: "
    << xml_escape(r.source) << " on " << xml_escape(d.name) << "</text>\n";
  std::string levels = std::to_string(d.level_count()) + " levels (" + to_string(d.levels.spacing()) + ")";
  if (d.is_colour()) {
    std::string names, counts;
    for (const ColourComponent& c : d.components) {
      names += (names.empty() ? "" : "/") + c.name;
      counts += (counts.empty() ? "" : "/") + std::to_string(c.levels.levels());
    }
    levels = names + " " + counts + " levels, each channel quantized against its own component";
  }
  s << "<text x=\"" << kLeft << "\" y=\"44\">" << xml_escape(levels) << ", " << r.width << "×" << r.height << " px; median of "
    << r.repeats << " runs per point, " << r.threads << " thread" << (r.threads > 1 ? "s" : "")
    << ", " << xml_escape(r.cpu) << "</text>\n";
  svg_panel(s, r, "quantize", "", r.primary_figure, r.primary_higher_is_better, 110,
            "Quantizer methods: error of what the display shows, against the method's own time");
  for (size_t i = 0; i < shade_knobs.size(); ++i) {
    svg_panel(s, r, "shade", shade_knobs[i], kShadeFigure, true,
              kPanelHeight + 70 + static_cast<double>(i) * (kPanelHeight - 40),
              "Shading setting " + shade_knobs[i] + ": the render against the converged render, against render time");
  }
  s << "</svg>\n";
  return s.str();
}

std::vector<std::string> write_report_files(const ReportResult& r, const std::string& dir) {
  prepare_out_dir(dir);
  std::vector<std::string> written;
  auto write = [&](const char* name, const std::string& text) {
    written.push_back((fs::path(dir) / name).string());
    write_text_file(written.back(), text);
  };
  write("report.csv", to_csv(r));
  write("report.json", to_json(r));
  write("report.svg", to_svg(r));
  return written;
}

}  // namespace phosphor::cli::report
