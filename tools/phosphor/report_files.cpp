#include "tools/phosphor/report_files.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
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

// Every figure name in first-seen order.
std::vector<std::string> figure_columns(const ReportResult& r) {
  std::vector<std::string> cols;
  for (const Row& row : r.rows) {
    for (const auto& f : row.figures) {
      if (std::find(cols.begin(), cols.end(), f.name) == cols.end()) cols.push_back(f.name);
    }
  }
  return cols;
}

// Whether `name` is one of the measures (quantizer_metrics(), shading_metrics()) rather than
// one colour component's share of one (gaussian_psnr_db_r).
bool is_measure(const std::string& name) {
  for (const auto* defs : {&quantizer_metrics(), &shading_metrics()}) {
    for (const MetricDef& m : *defs) {
      if (m.name == name) return true;
    }
  }
  return false;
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
  // A viewing condition per measure, not per column: on a colour display the measure's own
  // column holds the worst component and its condition says so and how each component is
  // measured alone; its _r, _g, _b columns share that condition (report.json has each
  // figure's own), so a row does not repeat the text for every component.
  for (const std::string& name : cols) {
    out << "," << name;
    if (is_measure(name)) out << "," << name << "_viewing_condition";
  }
  out << ",time_median_ms,time_min_ms,time_max_ms,time_mad_ms,runs,mpx_per_s,threads,pareto\n";
  for (const Row& row : r.rows) {
    out << row.variant.stage << "," << csv_field(row.variant.method) << ","
        << csv_field(settings_text(row.variant)) << "," << levels_text(row.levels) << "," << r.width << ","
        << r.height;
    for (const std::string& name : cols) {
      const metrics::Figure* f = find_figure(row, name);
      out << "," << (f ? number(f->value, 8) : "");
      if (is_measure(name)) out << "," << csv_field(f ? f->viewing_condition : "");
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
                         {"better", r.primary_higher_is_better ? "higher" : "lower"},
                         {"ranked_by", r.primary_higher_is_better ? "value" : "magnitude"}};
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

constexpr double kMinWidth = 960, kLeft = 80, kPlotWidth = 630, kPlotHeight = 460;
constexpr double kFontSize = 12, kSmallFontSize = 11;
constexpr double kWrapWidth = 860;  // heading and condition lines wrap here (from kLeft)
constexpr const char* kNoBreakSpace = "\u00a0";

// Splits `text` at spaces into lines no wider than `width` at `font_size` (a word longer
// than the line gets a line of its own).
std::vector<std::string> wrap(const std::string& text, double width, double font_size, bool bold = false) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && estimated_text_width(longer, font_size, bold) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && x1 > o.x0 && y0 < o.y1 && y1 > o.y0; }
  bool inside(const Box& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};

// One error-against-time panel of the rows of `stage` (and `knob`) that carry `figure`,
// starting at `top`: heading and viewing condition (wrapped), the plot with points, spread
// bars and labels, each knob's values as a curve, the Pareto front as a staircase, and a
// legend right of the plot sized to its text. Labels stay inside the plot; a point whose
// name finds no free room there gets a number, keyed under the axis. Writes the panel as
// a <g class="panel"> whose data-bounds hold its extent, and returns that extent.
Box svg_panel(std::ostringstream& out, const ReportResult& r, const std::string& stage, const std::string& knob,
              const std::string& figure, bool higher_is_better, double top, const std::string& heading) {
  std::ostringstream s;
  double right = kLeft + kWrapWidth;  // grows with the legend

  struct Point {
    const Row* row;
    double t, t_lo, t_hi, v;  // v as plotted
    bool infinite;
    double value;  // the figure itself (signed)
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
    // A lower-is-better figure is plotted as it is ranked, by magnitude (mark_pareto).
    const double v = higher_is_better ? f->value : std::abs(f->value);
    pts.push_back({&row, row.timing.median_ms, std::max(row.timing.min_ms, 1e-6),
                   std::max(row.timing.max_ms, 1e-6), v, std::isinf(v), f->value});
  }

  // Heading, then the figure and its viewing condition(s), wrapped to the panel.
  double y = top + 14;
  for (const std::string& line : wrap(heading, kWrapWidth, kFontSize, true)) {
    s << "<text x=\"" << kLeft << "\" y=\"" << y << "\" font-weight=\"bold\">" << xml_escape(line) << "</text>\n";
    y += 16;
  }
  const std::string plotted = higher_is_better ? figure : "|" + figure + "|";
  std::string condition = plotted + " (" + (higher_is_better ? "higher" : "lower") + " is better), viewing condition: ";
  if (conditions.empty()) condition += "no point";
  for (size_t i = 0; i < conditions.size() && i < 2; ++i) condition += (i ? "; and " : "") + conditions[i];
  if (conditions.size() > 2) condition += "; and others (report.csv)";
  for (const std::string& line : wrap(condition, kWrapWidth, kSmallFontSize)) {
    s << "<text x=\"" << kLeft << "\" y=\"" << y << "\" fill=\"#444\" font-size=\"" << kSmallFontSize << "\">"
      << xml_escape(line) << "</text>\n";
    y += 14;
  }
  const double kTop = y + 8, plot_w = kPlotWidth, plot_h = kPlotHeight;
  const Box plot{kLeft, kTop, kLeft + plot_w, kTop + plot_h};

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
  double bottom = kTop + plot_h + 36;
  s << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << bottom
    << "\" text-anchor=\"middle\">median run time per frame (log scale); bars: fastest to slowest run</text>\n";
  s << "<text transform=\"translate(20," << kTop + plot_h / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << xml_escape(plotted) << (r.display.is_colour() ? ", worst colour component" : "")
    << (higher_is_better ? " (better ↑)" : " (better ↓)") << "</text>\n";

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

  // Points and spread bars.
  std::vector<Box> taken;
  for (const Point& p : pts) {
    const double x = X(p.t), yp = Y(p.v, p.infinite);
    const char* colour_of = p.row->pareto ? "#d62728" : "#555";
    s << "<line x1=\"" << X(p.t_lo) << "\" y1=\"" << yp << "\" x2=\"" << X(p.t_hi) << "\" y2=\"" << yp
      << "\" stroke=\"" << colour_of << "\" stroke-width=\"1\"/>\n";
    s << "<circle cx=\"" << x << "\" cy=\"" << yp << "\" r=\"4.5\" fill=\""
      << (p.row->pareto ? "#d62728" : "white") << "\" stroke=\"" << colour_of << "\" stroke-width=\"1.5\">"
      << "<title>" << xml_escape(p.row->variant.label()) << ": " << number(p.value, 5) << ", "
      << time_label(p.t) << "</title></circle>\n";
    taken.push_back({x - 5, yp - 5, x + 5, yp + 5});
  }

  // Labels, front points first: beside the point, moving up or down until they overlap
  // nothing and lie inside the plot; failing that a number, keyed under the axis.
  const Box inner{plot.x0 + 2, plot.y0 + 2, plot.x1 - 2, plot.y1 - 2};
  auto place = [&](double x, double yp, double w, bool force, Box& b) {
    for (int attempt = 0; attempt < 40; ++attempt) {
      const double dy = (attempt % 2 ? -1 : 1) * 13.0 * ((attempt + 1) / 2);
      for (int side = 0; side < 2; ++side) {
        const double x0 = side == 0 ? x + 8 : x - 8 - w;
        b = {x0, yp + dy - 9, x0 + w, yp + dy + 4};
        if (b.inside(inner) && std::none_of(taken.begin(), taken.end(), [&](const Box& o) { return b.overlaps(o); })) {
          return true;
        }
      }
    }
    if (!force) return false;
    // Crowded everywhere: beside the point, pushed inside the plot.
    const double x0 = std::clamp(x + 8, inner.x0, inner.x1 - w), y0 = std::clamp(yp - 9, inner.y0, inner.y1 - 13);
    b = {x0, y0, x0 + w, y0 + 13};
    return true;
  };
  std::vector<const Point*> order;
  for (const Point& p : pts) order.push_back(&p);
  std::stable_partition(order.begin(), order.end(), [](const Point* p) { return p->row->pareto; });
  std::vector<std::string> key;  // "n name" of each numbered point
  for (const Point* p : order) {
    const double x = X(p->t), yp = Y(p->v, p->infinite);
    const char* colour_of = p->row->pareto ? "#d62728" : "#555";
    std::string text = p->row->variant.label() + (p->infinite ? " (∞: exact)" : "");
    Box b{};
    if (!place(x, yp, estimated_text_width(text, kFontSize), false, b)) {
      const std::string n = std::to_string(key.size() + 1);
      key.push_back(n + " " + text);
      text = n;
      place(x, yp, estimated_text_width(text, kFontSize), true, b);
    }
    taken.push_back(b);
    if (std::abs(b.y1 - 4 - yp) > 6 || b.x0 < x) {
      s << "<line x1=\"" << x << "\" y1=\"" << yp << "\" x2=\"" << (b.x0 < x ? b.x1 : b.x0) << "\" y2=\""
        << b.y1 - 8 << "\" stroke=\"#bbb\"/>\n";
    }
    s << "<text x=\"" << b.x0 << "\" y=\"" << b.y1 - 3 << "\" fill=\"" << colour_of << "\">" << xml_escape(text)
      << "</text>\n";
  }
  if (pts.empty()) {
    s << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << kTop + plot_h / 2
      << "\" text-anchor=\"middle\">no point has a finite " << xml_escape(figure) << "</text>\n";
  }
  if (!key.empty()) {
    // No-break spaces inside each entry, so that lines break only between entries.
    std::string line = "Numbered points (no room for their names):";
    for (std::string k : key) {
      for (size_t p = k.find(' '); p != std::string::npos; p = k.find(' ', p)) k.replace(p, 1, kNoBreakSpace);
      line += " " + k + ";";
    }
    line.pop_back();
    bottom += 6;
    for (const std::string& l : wrap(line, kWrapWidth, kSmallFontSize)) {
      bottom += 14;
      s << "<text x=\"" << kLeft << "\" y=\"" << bottom << "\" font-size=\"" << kSmallFontSize << "\" fill=\"#444\">"
        << xml_escape(l) << "</text>\n";
    }
  }

  // Legend, right of the plot, as wide as its longest line.
  const double lx = kLeft + plot_w + 16;
  double ly = kTop + 10;
  auto legend_text = [&](double x, double yb, const std::string& text, double size, bool bold) {
    s << "<text x=\"" << x << "\" y=\"" << yb << "\"" << (bold ? " font-weight=\"bold\"" : "");
    if (size != kFontSize) s << " font-size=\"" << size << "\"";
    s << ">" << xml_escape(text) << "</text>\n";
    right = std::max(right, x + estimated_text_width(text, size, bold));
  };
  s << "<circle cx=\"" << lx + 5 << "\" cy=\"" << ly << "\" r=\"4.5\" fill=\"#d62728\" stroke=\"#d62728\"/>\n";
  legend_text(lx + 16, ly + 4, "Pareto front: nothing is", kFontSize, false);
  legend_text(lx + 16, ly + 19, "both faster and better", kFontSize, false);
  ly += 40;
  s << "<circle cx=\"" << lx + 5 << "\" cy=\"" << ly << "\" r=\"4.5\" fill=\"white\" stroke=\"#555\" stroke-width=\"1.5\"/>\n";
  legend_text(lx + 16, ly + 4, "dominated by a front point", kFontSize, false);
  if (!knobs.empty()) {
    ly += 22;
    s << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 12 << "\" y2=\"" << ly
      << "\" stroke=\"#1f77b4\" stroke-width=\"1.2\"/>\n";
    legend_text(lx + 16, ly + 4, "one setting, its values in order", kFontSize, false);
  }
  ly += 28;
  legend_text(lx, ly, "front, fastest first", kFontSize, true);
  for (const Point* p : front) {
    ly += 16;
    legend_text(lx, ly, p->row->variant.label() + ": " + number(p->value, 4) + ", " + time_label(p->t), kSmallFontSize,
                false);
  }
  bottom = std::max(bottom, ly) + 12;

  const Box extent{0, top, right + 12, bottom};
  out << "<g class=\"panel\" data-bounds=\"" << extent.x0 << " " << extent.y0 << " " << extent.x1 << " "
      << extent.y1 << "\">\n"
      << s.str() << "</g>\n";
  return extent;
}

}  // namespace

double estimated_text_width(const std::string& text, double font_size, bool bold) {
  // Advance widths of DejaVu Sans (the first font the SVG asks for, and the widest of its
  // list), in em, measured with rsvg-convert; bold is wider by up to a quarter.
  double em = 0;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (text.compare(i, 2, kNoBreakSpace) == 0) {
      i += 2;
      em += 0.318;
      continue;
    }
    if (c >= 0x80) {  // one UTF-8 character (µ, ×, ∞, arrows, …): as wide as the widest of them
      i += (c >= 0xf0) ? 4 : (c >= 0xe0) ? 3 : (c >= 0xc0) ? 2 : 1;
      em += 1.0;
      continue;
    }
    ++i;
    double w = 0.636;  // digits, most lower-case letters
    if (std::strchr("ijl'", c)) w = 0.278;
    else if (std::strchr("IJ", c)) w = 0.295;
    else if (std::strchr(" .,", c)) w = 0.318;
    else if (std::strchr(":;/", c)) w = 0.337;
    else if (std::strchr("f-", c)) w = 0.361;
    else if (std::strchr("()[]tr", c)) w = 0.395;
    else if (std::strchr("\"_", c)) w = 0.5;
    else if (std::strchr("scz", c)) w = 0.55;
    else if (std::strchr("kvxy", c)) w = 0.592;
    else if (std::strchr("w", c)) w = 0.818;
    else if (std::strchr("=+<>&", c)) w = 0.838;
    else if (std::strchr("m%MW", c)) w = 1.0;
    else if (std::isupper(c)) w = 0.79;
    em += w;
  }
  return em * font_size * (bold ? 1.25 : 1.0);
}

std::string to_svg(const ReportResult& r) {
  // One panel for the quantizer methods, one per shading knob (each has its own reference).
  std::vector<std::string> shade_knobs;
  for (const Row& row : r.rows) {
    if (row.variant.stage != "shade" || row.variant.settings.empty() || !find_figure(row, kShadeFigure)) continue;
    const std::string& k = row.variant.settings.front().name;
    if (std::find(shade_knobs.begin(), shade_knobs.end(), k) == shade_knobs.end()) shade_knobs.push_back(k);
  }
  const DisplaySpec& d = r.display;
  std::ostringstream body;
  double right = kMinWidth;
  const std::string title = "Error against run time: " + r.source + " on " + d.name;
  body << "<text x=\"" << kLeft << "\" y=\"24\" font-size=\"16\" font-weight=\"bold\">" << xml_escape(title)
       << "</text>\n";
  right = std::max(right, kLeft + estimated_text_width(title, 16, true) + 12);
  std::string levels = std::to_string(d.level_count()) + " levels (" + to_string(d.levels.spacing()) + ")";
  if (d.is_colour()) {
    std::string names, counts;
    for (const ColourComponent& c : d.components) {
      names += (names.empty() ? "" : "/") + c.name;
      counts += (counts.empty() ? "" : "/") + std::to_string(c.levels.levels());
    }
    levels = names + " " + counts + " levels, each channel quantized against its own component; each point "
             "is plotted at its worst component's figure";
  }
  const std::string subtitle = levels + ", " + std::to_string(r.width) + "×" + std::to_string(r.height) +
                               " px; median of " + std::to_string(r.repeats) + " runs per point, " +
                               std::to_string(r.threads) + " thread" + (r.threads > 1 ? "s" : "") + ", " + r.cpu;
  double y = 44;
  for (const std::string& line : wrap(subtitle, kWrapWidth, kFontSize)) {
    body << "<text x=\"" << kLeft << "\" y=\"" << y << "\">" << xml_escape(line) << "</text>\n";
    y += 16;
  }
  Box panel = svg_panel(body, r, "quantize", "", r.primary_figure, r.primary_higher_is_better, y + 8,
                        "Quantizer methods: error of what the display shows, against the method's own time");
  right = std::max(right, panel.x1);
  for (const std::string& k : shade_knobs) {
    panel = svg_panel(body, r, "shade", k, kShadeFigure, true, panel.y1 + 24,
                      "Shading setting " + k + ": the render against the converged render, against render time");
    right = std::max(right, panel.x1);
  }
  const double width = std::ceil(right), height = std::ceil(panel.y1 + 12);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height
    << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"" << kFontSize << "\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" << body.str() << "</svg>\n";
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
