// For the report SVG tests: every <text> element's estimated extent (width by
// report::estimated_text_width, ascent 0.8 and descent 0.25 of the font size, rotated
// text turned with it) must lie inside the <g class="panel"> that holds it (its
// data-bounds), and every panel and every text outside panels inside the viewBox.
#pragma once

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "tools/phosphor/report_files.h"

namespace phosphor::testing {

inline std::string svg_attribute(const std::string& tag, const std::string& name) {
  const std::regex re("\\s" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : std::string();
}

inline std::string xml_unescape(std::string s) {
  const std::vector<std::pair<std::string, std::string>> entities = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  }
  return s;
}

struct TextBox {
  double x0, y0, x1, y1;
};

// Returns how many text elements were checked.
inline size_t expect_text_inside_panels(const std::string& svg) {
  const size_t root_end = svg.find('>');
  const std::string view_box = svg_attribute(svg.substr(0, root_end), "viewBox");
  double vx = 0, vy = 0, vw = 0, vh = 0;
  EXPECT_EQ(std::sscanf(view_box.c_str(), "%lf %lf %lf %lf", &vx, &vy, &vw, &vh), 4) << view_box;
  const TextBox view{vx, vy, vx + vw, vy + vh};
  auto expect_inside = [](const TextBox& b, const TextBox& in, const std::string& what) {
    constexpr double kSlack = 0.5;
    EXPECT_TRUE(b.x0 >= in.x0 - kSlack && b.x1 <= in.x1 + kSlack && b.y0 >= in.y0 - kSlack && b.y1 <= in.y1 + kSlack)
        << what << " spans x " << b.x0 << ".." << b.x1 << ", y " << b.y0 << ".." << b.y1 << " outside x " << in.x0
        << ".." << in.x1 << ", y " << in.y0 << ".." << in.y1;
  };
  std::vector<bool> group_is_panel;  // the open <g> elements
  std::vector<TextBox> panels;
  TextBox panel{};
  size_t checked = 0;
  const std::regex token("<(/?)(g|text)\\b([^>]*)>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), token); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    const bool closing = m[1].length() > 0;
    const std::string tag = m[2].str(), attrs = m[3].str();
    if (tag == "g") {
      if (closing) {
        if (!group_is_panel.empty()) group_is_panel.pop_back();
        continue;
      }
      const bool is_panel = svg_attribute(attrs, "class") == "panel";
      group_is_panel.push_back(is_panel);
      if (is_panel) {
        EXPECT_EQ(std::sscanf(svg_attribute(attrs, "data-bounds").c_str(), "%lf %lf %lf %lf", &panel.x0, &panel.y0,
                              &panel.x1, &panel.y1), 4);
        expect_inside(panel, view, "panel");
        for (const TextBox& other : panels) EXPECT_GE(panel.y0, other.y1) << "panels overlap";
        panels.push_back(panel);
      }
      continue;
    }
    if (closing) continue;
    const size_t start = static_cast<size_t>(m.position(0) + m.length(0));
    const std::string text = xml_unescape(svg.substr(start, svg.find("</text>", start) - start));
    const double size = svg_attribute(attrs, "font-size").empty() ? 12.0 : std::stod(svg_attribute(attrs, "font-size"));
    const double w = cli::report::estimated_text_width(text, size, svg_attribute(attrs, "font-weight") == "bold");
    const std::string anchor = svg_attribute(attrs, "text-anchor");
    const double shift = anchor == "middle" ? w / 2 : anchor == "end" ? w : 0.0;
    TextBox b{};
    const std::string transform = svg_attribute(attrs, "transform");
    if (!transform.empty()) {
      double tx = 0, ty = 0;
      EXPECT_EQ(std::sscanf(transform.c_str(), "translate(%lf,%lf) rotate(-90)", &tx, &ty), 2) << transform;
      b = {tx - 0.8 * size, ty - w + shift, tx + 0.25 * size, ty + shift};
    } else {
      const double x = std::stod(svg_attribute(attrs, "x")), y = std::stod(svg_attribute(attrs, "y"));
      b = {x - shift, y - 0.8 * size, x - shift + w, y + 0.25 * size};
    }
    const bool in_panel = std::find(group_is_panel.begin(), group_is_panel.end(), true) != group_is_panel.end();
    expect_inside(b, in_panel ? panel : view, "\"" + text + "\"" + (in_panel ? " (in its panel)" : ""));
    ++checked;
  }
  EXPECT_FALSE(panels.empty()) << "the SVG marks its panels";
  return checked;
}

}  // namespace phosphor::testing
