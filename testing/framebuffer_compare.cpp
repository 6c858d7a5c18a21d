#include "testing/framebuffer_compare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "driver/encode.h"
#include "driver/error.h"
#include "io/image_io.h"
#include "io/srgb.h"

namespace phosphor::testing {

Comparison compare_levels(const LevelFrame& expected, const LevelFrame& actual, const Tolerance& tol) {
  Comparison c;
  if (expected.width() != actual.width() || expected.height() != actual.height()) {
    c.size_matches = false;
    return c;
  }
  c.pixels = actual.pixel_count();
  int x0 = actual.width(), y0 = actual.height(), x1 = -1, y1 = -1;
  double sum = 0;
  for (int y = 0; y < actual.height(); ++y) {
    const uint8_t* e = expected.row(y);
    const uint8_t* a = actual.row(y);
    for (int x = 0; x < actual.width(); ++x) {
      const int d = std::abs(static_cast<int>(a[x]) - static_cast<int>(e[x]));
      if (!d) continue;
      ++c.differing;
      if (d > tol.max_level_diff) ++c.out_of_tolerance;
      c.max_level_diff = std::max(c.max_level_diff, d);
      sum += d;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
      if (!c.first) c.first = PixelDifference{x, y, e[x], a[x]};
    }
  }
  c.mean_abs_level_diff = c.pixels ? sum / c.pixels : 0.0;
  if (c.differing) c.bounding_box = Rect{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  c.passed = static_cast<double>(c.out_of_tolerance) <= tol.max_fraction * static_cast<double>(c.pixels);
  return c;
}

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string level_line(const DisplaySpec& spec, int k) {
  const uint32_t code = stored_value(spec, k);
  return "k=" + std::to_string(k) + ", I_k=" + fmt("%.6g", spec.levels[k]) + ", stored " +
         describe_stored(spec, code);
}

std::string bits_of(uint32_t v, int bits) {
  std::string s;
  for (int b = bits - 1; b >= 0; --b) s += ((v >> b) & 1u) ? '1' : '0';
  return s;
}

}  // namespace

std::string describe_comparison(const DisplaySpec& spec, const Comparison& c, const Tolerance& tol,
                                const LevelFrame& expected, const LevelFrame& actual) {
  std::ostringstream m;
  if (!c.size_matches) {
    m << "expected a " << expected.width() << "x" << expected.height() << " frame, got "
      << actual.width() << "x" << actual.height() << " (display '" << spec.name << "' is "
      << spec.width << "x" << spec.height << ")";
    return m.str();
  }
  const double share = c.pixels ? 100.0 * c.differing / c.pixels : 0.0;
  m << c.differing << " of " << c.pixels << " pixels differ (" << fmt("%.4g", share) << " %)";
  if (tol.max_level_diff > 0 || tol.max_fraction > 0) {
    m << ", " << c.out_of_tolerance << " by more than " << tol.max_level_diff
      << " level(s) (allowed: " << fmt("%.4g", 100.0 * tol.max_fraction) << " % of pixels)";
  }
  if (!c.differing) return m.str();
  const Rect& b = c.bounding_box;
  m << "\n  bounding box: x " << b.x << ".." << b.x + b.width - 1 << ", y " << b.y << ".."
    << b.y + b.height - 1 << " (" << b.width << "x" << b.height << ")";
  m << "\n  level difference: max " << c.max_level_diff << ", mean " << fmt("%.4g", c.mean_abs_level_diff)
    << " over all pixels";
  const PixelDifference& f = *c.first;
  m << "\n  first difference at (" << f.x << ", " << f.y << "):";
  m << "\n    expected " << level_line(spec, f.expected_level);
  m << "\n    actual   " << level_line(spec, f.actual_level);
  if (spec.width == expected.width() && spec.height == expected.height()) {
    const PixelLocation loc = locate_pixel(spec, f.x, f.y);
    const uint32_t e = stored_value(spec, f.expected_level);
    const uint32_t a = stored_value(spec, f.actual_level);
    char where[160];
    if (loc.bits < 8) {
      const unsigned mask = ((1u << loc.bits) - 1u) << loc.shift;
      std::snprintf(where, sizeof where, "byte %zu (0x%zx), bit%s %d%s (mask 0x%02x)", loc.byte, loc.byte,
                    loc.bits > 1 ? "s" : "", loc.shift,
                    loc.bits > 1 ? (".." + std::to_string(loc.shift + loc.bits - 1)).c_str() : "", mask);
    } else {
      std::snprintf(where, sizeof where, "bytes %zu..%zu (0x%zx), %s", loc.byte, loc.byte + loc.bits / 8 - 1,
                    loc.byte, loc.bits == 8 ? "one byte" :
                    spec.layout.bit_order == BitOrder::kMsbFirst ? "big-endian" : "little-endian");
    }
    m << "\n    in " << to_string(spec.layout.order) << " memory: " << where << ": expected "
      << bits_of(e, loc.bits) << ", actual " << bits_of(a, loc.bits);
  }
  if (actual.width() <= 80 && actual.height() <= 64) {
    m << "\n  expected, actual, difference (X):\n";
    const std::string e_art = ascii_art(spec, expected);
    const std::string a_art = ascii_art(spec, actual);
    const size_t w = static_cast<size_t>(actual.width());
    for (int y = 0; y < actual.height(); ++y) {
      const size_t at = static_cast<size_t>(y) * (w + 1);
      m << "    " << e_art.substr(at, w) << "   " << a_art.substr(at, w) << "   ";
      for (int x = 0; x < actual.width(); ++x) m << (actual.at(x, y) != expected.at(x, y) ? 'X' : '.');
      m << "\n";
    }
  }
  return m.str();
}

namespace {
constexpr char kDigits[] = "0123456789abcdefghijklmnopqrstuvwxyz";

char level_char(int k, int top) {
  if (k == 0) return '.';
  if (k == top) return '#';
  return k < 36 ? kDigits[k] : '?';
}
}  // namespace

std::string ascii_art(const DisplaySpec& spec, const LevelFrame& frame) {
  const int top = spec.level_count() - 1;
  std::string s;
  s.reserve(static_cast<size_t>(frame.height()) * (frame.width() + 1));
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) s += level_char(frame.at(x, y), top);
    s += '\n';
  }
  return s;
}

LevelFrame parse_ascii_art(const DisplaySpec& spec, const std::string& art) {
  std::vector<std::string> lines;
  std::istringstream in(art);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r')) line.pop_back();
    lines.push_back(line);
  }
  while (!lines.empty() && lines.front().empty()) lines.erase(lines.begin());
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  size_t indent = std::string::npos;
  for (const auto& l : lines) {
    if (!l.empty()) indent = std::min(indent, l.find_first_not_of(" \t"));
  }
  if (lines.size() != static_cast<size_t>(spec.height)) {
    throw Error(ErrorCode::kInvalidInput, "ASCII pattern has " + std::to_string(lines.size()) +
                                              " rows but display '" + spec.name + "' has " +
                                              std::to_string(spec.height));
  }
  const int top = spec.level_count() - 1;
  LevelFrame f(spec.width, spec.height, 1);
  for (int y = 0; y < spec.height; ++y) {
    const std::string row = lines[y].size() > indent ? lines[y].substr(indent) : "";
    if (row.size() != static_cast<size_t>(spec.width)) {
      throw Error(ErrorCode::kInvalidInput, "ASCII pattern row " + std::to_string(y) + " has " +
                                                std::to_string(row.size()) + " characters but display '" +
                                                spec.name + "' is " + std::to_string(spec.width) + " wide");
    }
    for (int x = 0; x < spec.width; ++x) {
      const char ch = row[x];
      int k = -1;
      if (ch == '.') k = 0;
      else if (ch == '#') k = top;
      else if (const char* p = std::strchr(kDigits, ch); p && ch) k = static_cast<int>(p - kDigits);
      if (k < 0 || k > top) {
        throw Error(ErrorCode::kInvalidInput,
                    std::string("ASCII pattern row ") + std::to_string(y) + " column " + std::to_string(x) +
                        ": '" + ch + "' is no level of display '" + spec.name + "' (levels 0.." +
                        std::to_string(top) + ": '.' for 0, '#' for " + std::to_string(top) +
                        ", 1-9 a-z for the levels between)");
      }
      f.at(x, y) = static_cast<uint8_t>(k);
    }
  }
  return f;
}

std::string write_difference_images(const DisplaySpec& spec, const LevelFrame& expected,
                                    const LevelFrame& actual, const std::string& stem) {
  const char* env = std::getenv("PHOSPHOR_TEST_OUTPUT_DIR");
  const std::filesystem::path dir = env && *env ? env : "phosphor-test-output";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  auto grey = [&](const LevelFrame& f) {
    Frame<uint8_t> img(f.width(), f.height(), 3);
    for (int y = 0; y < f.height(); ++y)
      for (int x = 0; x < f.width(); ++x)
        for (int c = 0; c < 3; ++c) img.at(x, y, c) = linear_to_srgb8(spec.levels[std::min<int>(f.at(x, y), spec.level_count() - 1)]);
    return img;
  };
  write_png((dir / (stem + ".expected.png")).string(), grey(expected));
  write_png((dir / (stem + ".actual.png")).string(), grey(actual));
  if (expected.width() == actual.width() && expected.height() == actual.height()) {
    Frame<uint8_t> diff(actual.width(), actual.height(), 3);
    for (int y = 0; y < actual.height(); ++y) {
      for (int x = 0; x < actual.width(); ++x) {
        const bool differs = actual.at(x, y) != expected.at(x, y);
        const uint8_t dim = linear_to_srgb8(0.25 * spec.levels[std::min<int>(actual.at(x, y), spec.level_count() - 1)]);
        diff.at(x, y, 0) = differs ? 255 : dim;
        diff.at(x, y, 1) = differs ? 0 : dim;
        diff.at(x, y, 2) = differs ? 0 : dim;
      }
    }
    write_png((dir / (stem + ".diff.png")).string(), diff);
  }
  return dir.string();
}

uint32_t crc32(const std::vector<uint8_t>& bytes) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t c = 0xFFFFFFFFu;
  for (uint8_t b : bytes) c = table[(c ^ b) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

bool update_goldens_requested() {
  const char* v = std::getenv("PHOSPHOR_UPDATE_GOLDEN");
  return v && *v && std::string(v) != "0";
}

}  // namespace phosphor::testing
